"""Screenshots of the web page's four modes for the README: ``docs/img/web/{open,draw,solve,play}.png``.

Run: ``python scripts/make_web_screenshots.py`` (about half a minute).  It starts
``displace serve`` on a free port and drives Debian's Chromium (``apt-get install
chromium``) with Playwright, as the browser tests do.
"""

from __future__ import annotations

import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

from playwright.sync_api import sync_playwright

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "img" / "web"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]  # fmt: skip


def world_point(page, svg: str, x: float, y: float) -> tuple[float, float]:
    return tuple(page.evaluate(
        """([sel, x, y]) => { const g = document.querySelector(sel + " g.world");
           const p = new DOMPoint(x, y).matrixTransform(g.getScreenCTM()); return [p.x, p.y]; }""",
        [svg, x, y],
    ))  # fmt: skip


def drag(page, svg: str, a: tuple[float, float], b: tuple[float, float]) -> None:
    page.mouse.move(*world_point(page, svg, *a))
    page.mouse.down()
    page.mouse.move(*world_point(page, svg, *b), steps=12)
    page.wait_for_timeout(300)
    page.mouse.move(*world_point(page, svg, *b), steps=2)
    page.mouse.up()
    page.wait_for_timeout(300)


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    server = subprocess.Popen([sys.executable, "-m", "displace", "serve", "--port", str(port)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    base = f"http://127.0.0.1:{port}"
    try:
        for _ in range(150):
            try:
                urllib.request.urlopen(base + "/api/riddles", timeout=2)
                break
            except OSError:
                time.sleep(0.2)
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path="/usr/bin/chromium", args=ARGS)
            page = browser.new_page(viewport={"width": 1360, "height": 800})

            def go(query: str) -> None:
                page.goto(base + "/" + query)
                page.wait_for_selector("body[data-ready=true]")

            go("")
            page.wait_for_selector("#riddle-list tbody tr")
            page.screenshot(path=OUT / "open.png")

            go("?riddle=thesis/obstacles-2&view=draw")
            svg = "#draw-svg"
            page.select_option("#draw-kind", "wall")
            page.click("[data-tool=rect]")
            page.mouse.click(*world_point(page, svg, 7, 2))  # a wall that overlaps O2
            page.mouse.click(*world_point(page, svg, 8, 5))
            page.click("[data-tool=select]")
            page.mouse.click(*world_point(page, svg, 2.5, 5))
            page.click("[data-tool=target]")
            page.wait_for_selector("#draw-problems li")
            page.wait_for_timeout(300)
            page.screenshot(path=OUT / "draw.png")

            go("?riddle=thesis/obstacles-8")
            page.click("#solve")
            page.wait_for_selector("#verdict:not([hidden])", timeout=60_000)
            page.click("#play-pause")  # pause, then show the middle of the second move
            page.evaluate("""() => { const s = document.querySelector('#scrub');
                             s.value = '1.45'; s.dispatchEvent(new Event('input')); }""")
            page.screenshot(path=OUT / "solve.png")

            go("?riddle=thesis/translation&view=play")
            svg = "#play-svg"
            drag(page, svg, (2.5, 5), (13, 5))  # M stops against O
            drag(page, svg, (7.5, 5), (7.5, 1))  # O slides down to the border
            page.mouse.click(*world_point(page, svg, 6.5, 5))  # select M: its turning handle shows
            page.click("#hint")
            page.wait_for_selector("#apply-hint:not([disabled])", timeout=30_000)
            page.screenshot(path=OUT / "play.png")
            browser.close()
    finally:
        server.terminate()
        server.wait(20)
    for name in ("open", "draw", "solve", "play"):
        print(f"wrote {OUT / (name + '.png')}")


if __name__ == "__main__":
    main()
