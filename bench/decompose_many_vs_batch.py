"""decompose_many(items, jobs=N) against the CLI's `batch` on the same shapes, interleaved.

    PYTHONPATH=build/python /usr/bin/python3 bench/decompose_many_vs_batch.py build/alphadecomp [N] [JOBS] [ROUNDS]

N MPEG-7 images (evenly spaced through ../shared/data/mpeg7, ALPHADECOMP_DATA overrides; default
300), JOBS threads (default 2), ROUNDS interleaved rounds (default 3). Per round, wall times of:
`batch @list -o DIR --no-svg -j JOBS` (decoding, tracing, decomposing on JOBS threads, writing
results.jsonl and summary.csv); decompose_many on masks decoded beforehand (tracing and
decomposing); and decompose_many on the same images decoded by PIL inside the timed region (PIL
runs on the calling thread, one image after the other). Prints the medians and the ratios to batch.
(`batch --stream` is one shape after the other, so it is not the yardstick.)
"""
import os
import pathlib
import statistics
import subprocess
import shutil
import sys
import tempfile
import time

import numpy as np
from PIL import Image

import alphadecomp as ad


def main():
    cli = sys.argv[1] if len(sys.argv) > 1 else "build/alphadecomp"
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 300
    jobs = int(sys.argv[3]) if len(sys.argv) > 3 else 2
    rounds = int(sys.argv[4]) if len(sys.argv) > 4 else 3
    data = pathlib.Path(os.environ.get("ALPHADECOMP_DATA", pathlib.Path(__file__).resolve().parents[2] / "shared" / "data"))
    images = sorted((data / "mpeg7").glob("*.gif"))
    if not images:
        print(f"no MPEG-7 images in {data / 'mpeg7'} (set ALPHADECOMP_DATA); skipping")
        return
    images = images[::max(1, len(images) // n)][:n]

    def masks():
        # The CLI's rule for images: the shape is what differs from the border's majority value.
        out = []
        for p in images:
            a = np.asarray(Image.open(p).convert("L"))
            border = np.concatenate([a[0], a[-1], a[:, 0], a[:, -1]])
            out.append(a != np.bincount(border).argmax())
        return out

    decoded = masks()
    work = pathlib.Path(tempfile.mkdtemp(prefix="many-vs-batch-"))
    (work / "list.txt").write_text("".join(f"{p}\n" for p in images))
    times = {"batch": [], "decompose_many(masks)": [], "decompose_many(PIL decode + masks)": []}
    for _ in range(rounds):
        t = time.perf_counter()
        run = subprocess.run([cli, "batch", f"@{work / 'list.txt'}", "-o", str(work / "out"), "--no-svg",
                              "-j", str(jobs)], capture_output=True, text=True)
        times["batch"].append(time.perf_counter() - t)
        assert run.returncode in (0, 2), run.stderr
        t = time.perf_counter()
        ad.decompose_many(decoded, jobs=jobs, on_error="return")
        times["decompose_many(masks)"].append(time.perf_counter() - t)
        t = time.perf_counter()
        ad.decompose_many(masks(), jobs=jobs, on_error="return")
        times["decompose_many(PIL decode + masks)"].append(time.perf_counter() - t)
    base = statistics.median(times["batch"])
    print(f"{len(images)} MPEG-7 images, jobs={jobs}, {rounds} interleaved rounds, load {os.getloadavg()[0]:.2f}")
    for name, ts in times.items():
        m = statistics.median(ts)
        print(f"  {name:36s} median {m:6.2f} s  ({m / base:.2f} x batch)  all: {', '.join(f'{x:.2f}' for x in ts)}")


    shutil.rmtree(work)


if __name__ == "__main__":
    main()
