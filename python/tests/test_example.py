"""The matplotlib example runs headless and writes a PNG."""
import os
import subprocess
import sys

import pytest

pytest.importorskip("matplotlib")


def run_example(examples, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, str(examples / "plot_decomposition.py"), *args],
                          capture_output=True, text=True, env=env)


@pytest.mark.parametrize("shape", ["animal", "holes"])
def test_writes_a_png(examples, tmp_path, shape):
    out = tmp_path / f"{shape}.png"
    run = run_example(examples, shape, "-o", str(out))
    assert run.returncode == 0, run.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out.stat().st_size > 5000  # more than an empty canvas


def test_reads_a_file(examples, test_data, tmp_path):
    out = tmp_path / "square.png"
    run = run_example(examples, str(test_data / "square_hole.geojson"), "-o", str(out))
    assert run.returncode == 0, run.stderr
    assert out.exists()


def test_bad_input_exits_2(examples, tmp_path):
    run = run_example(examples, str(tmp_path / "missing.poly"), "-o", str(tmp_path / "x.png"))
    assert run.returncode == 2
    assert "missing.poly" in run.stderr


# ---------------------------------------------------------------- notebook-style examples

def run_script(examples, name, *args, cwd=None):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, str(examples / name), *map(str, args)],
                          capture_output=True, text=True, env=env, cwd=cwd)


def test_mask_from_image_draws_a_dumbbell(examples, tmp_path):
    pytest.importorskip("PIL")
    run = run_script(examples, "mask_from_image.py")
    assert run.returncode == 0, run.stderr
    assert run.stdout.count("part ") >= 2  # at least the two bells


def test_mask_from_image_reads_a_file(examples, tmp_path, shared_data):
    pytest.importorskip("PIL")
    image = shared_data / "mpeg7" / "bat-1.gif"
    if not image.exists():
        pytest.skip(f"{image} not found; skipping")
    run = run_script(examples, "mask_from_image.py", image, tmp_path / "bat.png")
    assert run.returncode == 0, run.stderr
    assert (tmp_path / "bat.png").read_bytes()[:4] == b"\x89PNG"


def test_shapely_polygon(examples):
    pytest.importorskip("shapely")
    run = run_script(examples, "shapely_polygon.py")
    assert run.returncode == 0, run.stderr
    assert run.stdout.count("POLYGON") >= 2


def test_geojson_file(examples, tmp_path):
    import json

    run = run_script(examples, "geojson_file.py", examples / "buildings.geojson", tmp_path / "parts.geojson")
    assert run.returncode == 0, run.stderr
    parts = json.loads((tmp_path / "parts.geojson").read_text())["features"]
    assert {p["id"] for p in parts} == {"L-1", "T-2", "U-3"}
    assert all({"use", "storeys", "part", "area"} <= set(p["properties"]) for p in parts)
