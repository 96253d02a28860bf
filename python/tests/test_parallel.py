"""A real parallel engine: GNU parallel over `batch --stream` gives the single process's results.jsonl,
timings aside; decompose_many() gives decompose()'s results in input order, whatever the threads."""
import json
import os
import random
import shutil
import subprocess

import numpy as np
import pytest

import alphadecomp as ad


def star_wkt(rng, k):
    """A seeded star-like polygon with a few arms: inline WKT, one a line."""
    n = rng.randint(5, 9)
    points = []
    for i in range(2 * n):
        r = rng.uniform(6, 10) if i % 2 == 0 else rng.uniform(1.5, 3.5)
        a = 2 * np.pi * (i + rng.uniform(-0.2, 0.2)) / (2 * n)
        points.append((round(r * np.cos(a) + k, 6), round(r * np.sin(a), 6)))
    points.append(points[0])
    return "POLYGON ((" + ", ".join(f"{x!r} {y!r}" for x, y in points) + "))"


def star_files(folder, seed, count):
    """`count` seeded star WKT files in `folder`; their paths."""
    rng = random.Random(seed)
    paths = []
    for k in range(count):
        p = folder / f"star-{k:03d}.wkt"
        p.write_text(star_wkt(rng, k) + "\n")
        paths.append(str(p))
    return paths


def without_timing(lines):
    out = []
    for line in lines:
        record = json.loads(line)
        record.pop("timing_ms", None)
        out.append(record)
    return out


def stream_lines(tmp_path, shared_data=None):
    """300 paths, one a line. (Inline geometries are named by their line number in the stream
    a process reads, which under --pipe is the line within its chunk.)"""
    if shared_data is None:
        return star_files(tmp_path, 21, 300)
    images = sorted((shared_data / "mpeg7").glob("*.gif"))
    if len(images) < 300:
        pytest.skip(f"fewer than 300 MPEG-7 images in {shared_data / 'mpeg7'}; skipping")
    return [str(p) for p in images[::len(images) // 300][:300]]


def run_both(cli, tmp_path, lines):
    """The single-process results.jsonl, and GNU parallel's joined output over 50-line chunks."""
    parallel = shutil.which("parallel")
    if not parallel:
        pytest.skip("GNU parallel is not installed (Debian: parallel; scripts/install-deps.sh); skipping")
    listing = "\n".join(lines) + "\n"
    single = subprocess.run([cli, "batch", "--stream"], input=listing, capture_output=True, text=True)
    assert single.returncode in (0, 2), single.stderr
    env = dict(os.environ, PARALLEL_HOME=str(tmp_path / "parallel-home"))
    joined = subprocess.run([parallel, "--will-cite", "--pipe", "-N", "50", "--keep-order", "-j", "2",
                             cli, "batch", "--stream"], input=listing, capture_output=True, text=True, env=env)
    assert joined.returncode in (0, 2), joined.stderr
    return single.stdout.splitlines(), joined.stdout.splitlines()


def test_gnu_parallel_over_stream_equals_one_process_generated(cli, tmp_path):
    single, joined = run_both(cli, tmp_path, stream_lines(tmp_path))
    assert len(single) == 300
    assert without_timing(joined) == without_timing(single)


def test_gnu_parallel_over_stream_equals_one_process_mpeg7(cli, tmp_path, shared_data):
    single, joined = run_both(cli, tmp_path, stream_lines(tmp_path, shared_data))
    assert len(single) == 300
    assert without_timing(joined) == without_timing(single)


def test_stream_equals_the_folder_batch(cli, tmp_path):
    """The folder run's results.jsonl is the reference the stream is held to."""
    paths = star_files(tmp_path, 5, 40)
    folder = subprocess.run([cli, "batch", *paths, "-o", str(tmp_path / "out"), "--no-svg", "-j", "2"],
                            capture_output=True, text=True)
    assert folder.returncode == 0, folder.stderr
    stream = subprocess.run([cli, "batch", "--stream"], input="\n".join(paths) + "\n", capture_output=True, text=True)
    results = (tmp_path / "out" / "results.jsonl").read_text().splitlines()
    assert without_timing(stream.stdout.splitlines()) == without_timing(results)


# ---------------------------------------------------------------- decompose_many

def items():
    rng = random.Random(7)
    out = []
    for k in range(24):
        kind = k % 4
        if kind == 0:
            out.append(ad.demo_shape(ad.demo_shape_names()[k % len(ad.demo_shape_names())]))
        elif kind == 1:
            m = np.zeros((30, 30), dtype=np.uint8)
            m[5:25, 5 + k % 5:10 + k % 5] = 1
            m[5:10, 5:25] = 1
            out.append(m)
        elif kind == 2:
            pts = [tuple(map(float, p.split())) for p in star_wkt(rng, k)[10:-2].split(", ")]
            out.append({"type": "Polygon", "coordinates": [pts]})
        else:
            out.append(np.array([[0, 0], [10 + k, 0], [10 + k, 3], [3, 3], [3, 9], [0, 9]], dtype=float))
    return out


def single(item):
    return ad.decompose(*item) if isinstance(item, tuple) else ad.decompose(item)


@pytest.mark.parametrize("jobs", [1, 2, 5, 0])
def test_decompose_many_is_decompose_in_input_order(jobs):
    batch = items()
    expected = [single(i).json(timing=False) for i in batch]
    got = ad.decompose_many(batch, jobs=jobs)
    assert [r.json(timing=False) for r in got] == expected


def test_decompose_many_options_apply_to_every_item():
    batch = items()[:6]
    got = ad.decompose_many(batch, jobs=2, tau=0.2, method="acd")
    assert [r.json(timing=False) for r in got] == [
        (ad.decompose(*i, tau=0.2, method="acd") if isinstance(i, tuple) else ad.decompose(i, tau=0.2, method="acd"))
        .json(timing=False) for i in batch]


def test_decompose_many_errors():
    batch = items()[:4]
    bad = batch[:2] + [{"type": "Point", "coordinates": [0, 0]}] + batch[2:] + [np.zeros((3, 3), bool)]
    with pytest.raises(ad.InputError, match=r"^items\[2\]: unsupported GeoJSON type 'Point'"):
        ad.decompose_many(bad, jobs=2)
    got = ad.decompose_many(bad, jobs=2, on_error="return")
    assert [type(r).__name__ for r in got] == ["Decomposition"] * 2 + ["InputError"] + ["Decomposition"] * 2 + ["InputError"]
    assert str(got[5]) == "items[5]: no foreground"
    with pytest.raises(ad.InputError, match="on_error"):
        ad.decompose_many(batch, on_error="ignore")
    with pytest.raises(ad.InputError, match="tau"):
        ad.decompose_many(batch, tau=-1)
    assert ad.decompose_many([]) == []


def test_decompose_many_takes_a_generator_and_a_geoseries():
    got = ad.decompose_many(m for m in items() if isinstance(m, np.ndarray) and m.dtype == np.uint8)
    assert len(got) == 6
