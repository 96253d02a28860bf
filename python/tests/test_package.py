"""`pip install .` from a copy of the repository, offline, in a venv made with --system-site-packages
and for the user; then the installed package: version, stubs, py.typed, the CLI. Its own ctest test
(python_pip_install), since it builds the library once more.

The stub check runs everywhere: the stubs (alphadecomp/_core.pyi) name exactly what the module has."""
import ast
import os
import pathlib
import re
import shutil
import subprocess
import sys

import pytest

import alphadecomp as ad
from alphadecomp import _core

REPO = pathlib.Path(__file__).resolve().parents[2]
PACKAGE = REPO / "python" / "alphadecomp"


def cmake_version():
    return re.search(r"project\(\s*alphadecomp\s+VERSION\s+([0-9.]+)", (REPO / "CMakeLists.txt").read_text()).group(1)


def stub_names():
    tree = ast.parse((PACKAGE / "_core.pyi").read_text())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            top.add(node.name)
            members[node.name] = {n.name if isinstance(n, ast.FunctionDef) else n.target.id
                                  for n in node.body if isinstance(n, (ast.FunctionDef, ast.AnnAssign))}
        elif isinstance(node, ast.FunctionDef):
            top.add(node.name)
        elif isinstance(node, ast.AnnAssign) and node.target.id.startswith("__"):
            top.add(node.target.id)
    return top, members


def test_version_is_the_cmake_projects():
    assert ad.__version__ == cmake_version()


def test_stubs_name_what_the_module_has():
    top, members = stub_names()
    public = {n for n in dir(_core) if not n.startswith("_")} | {"__version__"}
    assert top == public
    for cls, names in members.items():
        runtime = getattr(_core, cls)
        if issubclass(runtime, Exception):
            continue
        attrs = {n for n in vars(runtime) if not n.startswith("_") or n in ("__len__", "__getitem__", "__geo_interface__")}
        assert names == attrs, cls


def test_package_exports_everything_it_lists():
    assert sorted(ad.__all__) == sorted(set(ad.__all__))
    for name in ad.__all__:
        assert hasattr(ad, name), name


# ---------------------------------------------------------------- pip install .

def copy_sources(dest):
    """The files of a clone: git's list when this is a checkout, else the tree less build outputs."""
    if dest.exists():
        # Keep scikit-build's folder: a rerun then builds incrementally.
        for child in dest.iterdir():
            if child.name != "_skbuild":
                shutil.rmtree(child) if child.is_dir() else child.unlink()
    dest.mkdir(parents=True, exist_ok=True)
    listed = subprocess.run(["git", "-C", str(REPO), "ls-files", "-co", "--exclude-standard", "-z"],
                            capture_output=True)
    if listed.returncode == 0:
        files = [f for f in listed.stdout.decode().split("\0") if f]
    else:
        ignored = {"build", "_skbuild", "dist", ".git", "__pycache__"}
        files = [str(p.relative_to(REPO)) for p in REPO.rglob("*")
                 if p.is_file() and not ignored & set(p.relative_to(REPO).parts) and not p.name.startswith("build")]
    for f in files:
        src = REPO / f
        if src.is_file():
            (dest / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / f)


def clean_env(**extra):
    """No PYTHONPATH to the build tree, no network for pip; the build as parallel as the cores (ninja
    would start two jobs more)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "PIP_", "VIRTUAL_ENV"))}
    env.setdefault("CMAKE_BUILD_PARALLEL_LEVEL", str(len(os.sched_getaffinity(0))))
    env.update(PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1", PYTHONDONTWRITEBYTECODE="1", **extra)
    return env


def run(cmd, **kw):
    done = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)
    assert done.returncode == 0, f"{cmd}\n{done.stdout[-4000:]}\n{done.stderr[-4000:]}"
    return done.stdout


CHECK = """
import json, pathlib, sys
import alphadecomp
package = pathlib.Path(alphadecomp.__file__).parent
r = alphadecomp.decompose(*alphadecomp.demo_shape("animal"))
print(json.dumps({"file": str(package), "version": alphadecomp.__version__, "parts": len(r.components),
                  "files": sorted(p.name for p in package.iterdir())}))
"""


def check_installed(python, env, prefix):
    import json

    info = json.loads(run([python, "-c", CHECK], env=env, cwd="/"))
    assert info["file"].startswith(str(prefix)), info
    assert info["version"] == cmake_version() and info["parts"] > 1
    assert {"__init__.py", "_geo.py", "_core.pyi", "py.typed"} <= set(info["files"])
    assert any(f.startswith("_core.") and f.endswith(".so") for f in info["files"])
    shown = run([python, "-m", "pip", "show", "alphadecomp"], env=env, cwd="/")
    assert f"Version: {cmake_version()}" in shown.splitlines()


@pytest.fixture(scope="module")
def pip_sources():
    if not os.environ.get("ALPHADECOMP_PIP_TEST_DIR"):
        pytest.skip("ALPHADECOMP_PIP_TEST_DIR is not set (ctest's python_pip_install sets it); skipping")
    if not shutil.which("cmake") or not pathlib.Path("/usr/bin/python3").exists():
        pytest.skip("cmake or /usr/bin/python3 missing; skipping")
    root = pathlib.Path(os.environ["ALPHADECOMP_PIP_TEST_DIR"])
    copy_sources(root / "src")
    return root


def test_pip_install_in_a_venv(pip_sources):
    venv = pip_sources / "venv"
    shutil.rmtree(venv, ignore_errors=True)
    run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", venv], env=clean_env())
    env = clean_env()
    run([venv / "bin" / "pip", "install", "--no-build-isolation", "."], env=env, cwd=pip_sources / "src")
    check_installed(venv / "bin" / "python", env, venv)
    cli = venv / "bin" / "alphadecomp"
    assert cli.exists() and os.access(cli, os.X_OK)
    assert run([cli, "--version"], env=env).strip() == f"alphadecomp {cmake_version()}"
    assert '"components"' in run([cli, "decompose", pip_sources / "src" / "tests" / "data" / "square.wkt"], env=env)


def test_pip_install_for_the_user(pip_sources):
    user = pip_sources / "user"
    shutil.rmtree(user, ignore_errors=True)
    env = clean_env(PYTHONUSERBASE=str(user))
    # Debian marks its Python as externally managed; --user installs beside it, in PYTHONUSERBASE.
    run(["/usr/bin/python3", "-m", "pip", "install", "--user", "--break-system-packages", "--no-build-isolation", "."],
        env=env, cwd=pip_sources / "src")
    check_installed("/usr/bin/python3", env, user)
    assert os.access(user / "bin" / "alphadecomp", os.X_OK)
