#!/usr/bin/env python3
"""How much of the process's wall time `timing_ms.total` accounts for.

Runs `decompose` on each input RUNS times (a fresh process each, interleaved
over the inputs), takes the fastest run of each, and compares its
timing_ms.total with the wall time minus start-up. Start-up is the fastest
wall time of the process on a triangle minus that run's own total.

    scripts/timing-coverage.py CLI [FILES...]     (default: ../shared/data/mpeg7-tracings/*.poly)

Prints one line per input and the median and worst coverage.
"""
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

RUNS = int(os.environ.get("RUNS", "3"))


def run(cli, path):
    t0 = time.perf_counter()
    out = subprocess.run([cli, "decompose", str(path), "-o", "-"], check=True, capture_output=True, text=True).stdout
    wall = (time.perf_counter() - t0) * 1000
    return wall, json.loads(out)["timing_ms"]


def fastest(cli, path):
    best = None
    for _ in range(RUNS):
        wall, t = run(cli, path)
        if best is None or wall < best[0]:
            best = (wall, t)
    return best


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    cli = sys.argv[1]
    files = [pathlib.Path(f) for f in sys.argv[2:]]
    if not files:
        data = pathlib.Path(__file__).resolve().parents[1].parent / "shared" / "data" / "mpeg7-tracings"
        if not data.is_dir():
            print(f"timing-coverage: no data at {data}; skipping", file=sys.stderr)
            return 0
        files = sorted(data.glob("*.poly"))
    with tempfile.NamedTemporaryFile("w", suffix=".wkt", delete=False) as f:
        f.write("POLYGON ((0 0, 1 0, 0 1, 0 0))\n")
        triangle = f.name
    wall, t = fastest(cli, triangle)
    os.unlink(triangle)
    startup = wall - t["total"]
    print(f"start-up: {startup:.2f} ms (triangle: wall {wall:.2f} ms, total {t['total']:.2f} ms)")
    coverage = []
    for path in files:
        wall, t = fastest(cli, path)
        c = t["total"] / (wall - startup)
        coverage.append((c, path.name))
        print(f"{path.name}: wall {wall:.2f} ms, total {t['total']:.2f} ms, coverage {c:.3f}")
    cs = [c for c, _ in coverage]
    worst = min(coverage)
    print(f"coverage over {len(cs)} inputs: median {statistics.median(cs):.3f}, worst {worst[0]:.3f} ({worst[1]})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
