"""Load test of ``displace serve``: many concurrent clients for a while, on this machine only.

Run: ``python benchmarks/web_load.py`` (default: 50 clients for 60 s against a server it
starts itself on 127.0.0.1 with 2 workers; ``--url http://127.0.0.1:PORT`` uses a running
one, loopback addresses only).  Each client loops over a mix of requests: the riddle list
and documents, validation of thesis riddles and of broken ones, travel queries, solves of
thesis riddles (followed until they end) and of invalid riddles, malformed JSON, and now
and then an oversized body.  It prints, per kind of request, the answers' status codes and
the p50/p95 latency, the server's memory (its own process and the workers) over the run,
and whether any 5xx other than 503 (a full queue) was seen — the exit code is 1 if so.
Results also go to ``benchmarks/results/web-load.{json,txt}``.
"""

from __future__ import annotations

import argparse
import http.client
import json
import os
import random
import socket
import statistics
import subprocess
import sys
import threading
import time
from collections import Counter, defaultdict
from pathlib import Path
from urllib.parse import urlsplit

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

import contextlib

from displace.bench.machine import machine_info
from displace.web import library

THESIS = ["thesis/translation", "thesis/rotation", "thesis/obstacles-2", "thesis/obstacles-4",
          "thesis/obstacles-6", "thesis/obstacles-8", "thesis/counterheuristic"]  # fmt: skip
LOOPBACK = ("127.", "localhost", "::1", "[::1]")


def broken_riddles() -> list[dict]:
    """Invalid documents of several kinds: overlap, self-intersection, unknown target, bad format."""
    base = library.bundled_document("thesis/obstacles-2")
    overlap = json.loads(json.dumps(base))
    overlap["pieces"][1]["polygon"] = overlap["pieces"][0]["polygon"]
    bow = json.loads(json.dumps(base))
    bow["pieces"][1]["polygon"] = [[7, 7], [8, 8], [8, 7], [7, 8]]
    target = json.loads(json.dumps(base))
    target["targets"][0]["piece"] = "nobody"
    fmt = json.loads(json.dumps(base))
    fmt["format"] = "displace-riddle/9"
    del fmt["border"]
    return [overlap, bow, target, fmt]


class Client:
    """One keep-alive connection that records (kind, status, seconds) of every request."""

    def __init__(self, host: str, port: int, record) -> None:
        self.host, self.port, self.record = host, port, record
        self.conn = http.client.HTTPConnection(host, port, timeout=60)

    def call(
        self, kind: str, method: str, path: str, body: bytes | None = None
    ) -> tuple[int, bytes]:
        headers = {"Content-Type": "application/json"} if body is not None else {}
        t0 = time.perf_counter()
        try:
            self.conn.request(method, path, body=body, headers=headers)
            res = self.conn.getresponse()
            data = res.read()
            status = res.status
        except (OSError, http.client.HTTPException) as exc:
            self.conn.close()
            self.conn = http.client.HTTPConnection(self.host, self.port, timeout=60)
            self.record(kind, f"error:{type(exc).__name__}", time.perf_counter() - t0)
            return 0, b""
        self.record(kind, status, time.perf_counter() - t0)
        if res.getheader("connection", "").lower() == "close":
            self.conn.close()
            self.conn = http.client.HTTPConnection(self.host, self.port, timeout=60)
        return status, data


def client_loop(
    client: Client, rng: random.Random, docs: dict, broken: list, deadline: float
) -> None:
    big = b'{"riddle": "' + b"x" * (4 * 1024 * 1024 + 10) + b'"}'
    while time.monotonic() < deadline:
        r = rng.random()
        name = rng.choice(THESIS)
        if r < 0.15:
            client.call("list", "GET", "/api/riddles")
        elif r < 0.30:
            client.call("riddle", "GET", f"/api/riddles/{name}")
        elif r < 0.42:
            client.call("validate", "POST", "/api/validate", json.dumps(docs[name]).encode())
        elif r < 0.54:
            client.call(
                "validate-invalid", "POST", "/api/validate", json.dumps(rng.choice(broken)).encode()
            )
        elif r < 0.66:
            doc = docs[name]
            piece = doc["pieces"][0]["id"]
            body = {
                "riddle": doc,
                "piece": piece,
                "direction": rng.choice([[1, 0], [0, 1], [-1, 0], [0, -1]]),
            }
            client.call("travel", "POST", "/api/travel", json.dumps(body).encode())
        elif r < 0.74:
            client.call(
                "solve-invalid",
                "POST",
                "/api/solve",
                json.dumps({"riddle": rng.choice(broken)}).encode(),
            )
        elif r < 0.78:
            client.call("malformed", "POST", "/api/validate", b'{"format": "displace-riddle/1", ')
        elif r < 0.785:
            client.call("oversized", "POST", "/api/solve", big)
        else:
            status, data = client.call(
                "solve", "POST", "/api/solve", json.dumps({"name": name, "time_limit": 5}).encode()
            )
            if status == 202:
                job = json.loads(data)["job"]
                while time.monotonic() < deadline + 30:
                    s, d = client.call("job", "GET", f"/api/jobs/{job}")
                    if s != 200 or json.loads(d)["state"] in ("done", "cancelled", "failed"):
                        break
                    time.sleep(0.25)
            elif status == 503:
                time.sleep(rng.uniform(0.2, 1.0))  # a polite client backs off a little


def rss_mib(pid: int) -> float:
    try:
        with open(f"/proc/{pid}/status", encoding="ascii") as fh:
            for line in fh:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    return 0.0


def children(pid: int) -> list[int]:
    """The child processes of ``pid``, whichever of its threads started them."""
    kids = []
    for task in Path(f"/proc/{pid}/task").glob("*"):
        with contextlib.suppress(OSError):
            kids += [int(c) for c in (task / "children").read_text(encoding="ascii").split()]
    return kids


def percentile(values: list[float], q: float) -> float:
    if not values:
        return float("nan")
    if len(values) == 1:
        return values[0]
    return statistics.quantiles(values, n=100, method="inclusive")[round(q) - 1]


def start_server(workers: int) -> tuple[subprocess.Popen, str]:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    proc = subprocess.Popen(
        [sys.executable, "-m", "displace", "serve", "--port", str(port), "--workers", str(workers)],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )  # fmt: skip
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        try:
            c = http.client.HTTPConnection("127.0.0.1", port, timeout=2)
            c.request("GET", "/api/riddles")
            if c.getresponse().status == 200:
                return proc, url
        except OSError:
            time.sleep(0.2)
    proc.kill()
    raise SystemExit("the server did not start")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--clients", type=int, default=50)
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument(
        "--workers", type=int, default=2, help="workers of the server this script starts"
    )
    ap.add_argument("--url", help="a running server on this machine (loopback only)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", type=Path, default=Path(__file__).parent / "results")
    ap.add_argument("--stem", default="web-load")
    args = ap.parse_args(argv)

    proc = None
    if args.url:
        url = args.url
        if not urlsplit(url).hostname or not urlsplit(url).hostname.startswith(LOOPBACK):
            raise SystemExit(
                "only a server on this machine (127.0.0.1, localhost, ::1) may be loaded"
            )
        server_pid = None
    else:
        proc, url = start_server(args.workers)
        server_pid = proc.pid
    parts = urlsplit(url)
    host, port = parts.hostname, parts.port or 80

    docs = {n: library.bundled_document(n) for n in THESIS}
    broken = broken_riddles()
    lock = threading.Lock()
    samples: list[tuple[str, object, float]] = []

    def record(kind: str, status: object, seconds: float) -> None:
        with lock:
            samples.append((kind, status, seconds))

    load_before = machine_info()["load_average"]
    memory: list[tuple[float, float, float]] = []  # (t, server MiB, workers MiB)
    t_start = time.monotonic()
    deadline = t_start + args.seconds
    stop = threading.Event()

    def watch_memory() -> None:
        while not stop.is_set():
            if server_pid:
                kids = children(server_pid)
                memory.append(
                    (time.monotonic() - t_start, rss_mib(server_pid), sum(rss_mib(k) for k in kids))
                )
            stop.wait(0.5)

    watcher = threading.Thread(target=watch_memory, daemon=True)
    watcher.start()
    threads = []
    for k in range(args.clients):
        c = Client(host, port, record)
        t = threading.Thread(
            target=client_loop,
            args=(c, random.Random(args.seed * 1000 + k), docs, broken, deadline),
        )
        t.start()
        threads.append(t)
    for t in threads:
        t.join(timeout=args.seconds + 120)
    elapsed = time.monotonic() - t_start
    stop.set()
    watcher.join()
    if proc is not None:
        proc.terminate()
        try:
            proc.wait(20)
        except subprocess.TimeoutExpired:
            proc.kill()

    by_kind: dict[str, list] = defaultdict(list)
    for kind, status, secs in samples:
        by_kind[kind].append((status, secs))
    statuses = Counter(str(s) for _, s, _ in samples)
    bad = {
        s: n
        for s, n in statuses.items()
        if (s.isdigit() and int(s) >= 500 and s != "503") or s.startswith("error")
    }
    lines = [
        f"displace web load: {args.clients} clients for {args.seconds:g} s against {url} "
        f"({args.workers if proc else '?'} workers); {len(samples)} requests in {elapsed:.1f} s "
        f"({len(samples) / elapsed:.1f}/s)",
        "",
        f"{'request':<18} {'count':>7}  {'p50 ms':>8} {'p95 ms':>8}  statuses",
    ]
    table = {}
    for kind in sorted(by_kind):
        rows = by_kind[kind]
        secs = sorted(s for _, s in rows)
        counts = Counter(str(st) for st, _ in rows)
        p50, p95 = percentile(secs, 50) * 1000, percentile(secs, 95) * 1000
        table[kind] = {
            "count": len(rows),
            "p50_ms": round(p50, 2),
            "p95_ms": round(p95, 2),
            "statuses": dict(counts),
        }
        lines.append(
            f"{kind:<18} {len(rows):>7}  {p50:>8.1f} {p95:>8.1f}  "
            + ", ".join(f"{s}: {n}" for s, n in sorted(counts.items()))
        )
    all_secs = sorted(s for _, _, s in samples)
    overall = {
        "p50_ms": round(percentile(all_secs, 50) * 1000, 2),
        "p95_ms": round(percentile(all_secs, 95) * 1000, 2),
    }
    lines += ["", f"all requests: p50 {overall['p50_ms']:.1f} ms, p95 {overall['p95_ms']:.1f} ms; statuses: "
              + ", ".join(f"{s}: {n}" for s, n in sorted(statuses.items()))]  # fmt: skip
    mem = {}
    if memory:
        server = [m[1] for m in memory]
        workers = [m[2] for m in memory]
        third = max(1, len(memory) // 3)
        mem = {
            "server_mib": {"start": round(server[0], 1), "peak": round(max(server), 1), "end": round(server[-1], 1),
                           "mean_first_third": round(statistics.mean(server[:third]), 1),
                           "mean_last_third": round(statistics.mean(server[-third:]), 1)},
            "workers_mib": {"start": round(workers[0], 1), "peak": round(max(workers), 1), "end": round(workers[-1], 1)},
        }  # fmt: skip
        lines.append(
            f"server memory (RSS): {mem['server_mib']['start']} MiB at the start, peak "
            f"{mem['server_mib']['peak']}, {mem['server_mib']['end']} at the end (mean of the first "
            f"third {mem['server_mib']['mean_first_third']}, of the last third "
            f"{mem['server_mib']['mean_last_third']}); workers together: peak {mem['workers_mib']['peak']} MiB"
        )
    lines.append(
        "5xx other than 503: " + (", ".join(f"{s}: {n}" for s, n in bad.items()) if bad else "none")
    )
    machine = machine_info()
    lines.append(f"machine: {os.cpu_count()} cores, load average {load_before} before the run, "
                 f"{machine['load_average']} after it (shared with other sessions: timings are rough)")  # fmt: skip
    text = "\n".join(lines)
    print(text)
    args.out.mkdir(parents=True, exist_ok=True)
    result = {"settings": {"clients": args.clients, "seconds": args.seconds, "workers": args.workers, "url": url},
              "requests": len(samples), "elapsed_s": round(elapsed, 2), "by_request": table, "overall": overall,
              "statuses": dict(statuses), "memory": mem, "bad_5xx": bad, "load_average_before": load_before,
              "machine": machine}  # fmt: skip
    (args.out / f"{args.stem}.json").write_text(
        json.dumps(result, indent=2) + "\n", encoding="utf-8"
    )
    (args.out / f"{args.stem}.txt").write_text(text + "\n", encoding="utf-8")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
