"""MP4 output, written by ffmpeg: tested wherever ffmpeg is installed (CI installs it)."""

from __future__ import annotations

import shutil
import subprocess

import pytest
from typer.testing import CliRunner

from displace.cli import app

runner = CliRunner()

if shutil.which("ffmpeg") is None:  # loud: CI installs ffmpeg, so a skip here means a setup gap
    pytest.skip(
        "MP4 NOT TESTED: ffmpeg is not on PATH (Debian/Ubuntu: apt-get install -y ffmpeg)",
        allow_module_level=True,
    )


def test_solve_writes_an_mp4_animation(tmp_path, monkeypatch):
    import displace.render.animate as animate

    monkeypatch.setattr(animate, "frames_per_move", lambda fps, spm: 3)  # a short film
    mp4 = tmp_path / "s.mp4"
    result = runner.invoke(
        app, ["solve", "thesis/translation", "--animate", str(mp4), "--time-limit", "30"]
    )
    assert result.exit_code == 0, result.output
    data = mp4.read_bytes()
    assert data[4:8] == b"ftyp", data[:16]  # an ISO base media (MP4) file
    probe = shutil.which("ffprobe")
    if probe is not None:
        out = subprocess.run(
            [probe, "-v", "error", "-select_streams", "v:0", "-count_frames",
             "-show_entries", "stream=codec_name,width,nb_read_frames", "-of", "csv=p=0", str(mp4)],
            capture_output=True, text=True, check=True,
        ).stdout.strip()  # fmt: skip
        codec, width, frames = out.split(",")
        assert codec == "h264" and int(width) % 2 == 0 and int(frames) >= 3 * 3
