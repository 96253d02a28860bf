"""`pip install .`: the Python package `alphadecomp` and the `alphadecomp` CLI.

Built with Debian's scikit-build, setuptools, pybind11 and CMake, offline:

    pip install --no-build-isolation .

The version is the CMake project's (CMakeLists.txt), so there is one place to
change it. CMake builds only the library (linked in statically), the module
and the CLI; the tests and benchmarks are off (CMakeLists.txt, SKBUILD).
"""
import pathlib
import re

from skbuild import setup

HERE = pathlib.Path(__file__).resolve().parent


def cmake_version():
    text = (HERE / "CMakeLists.txt").read_text()
    match = re.search(r"project\(\s*alphadecomp\s+VERSION\s+([0-9][0-9.]*)", text)
    if not match:
        raise RuntimeError("no `project(alphadecomp VERSION x.y.z ...)` in CMakeLists.txt")
    return match.group(1)


setup(
    name="alphadecomp",
    version=cmake_version(),
    description="alpha-decomposition of polygons, masks and geometries into natural parts",
    long_description=(HERE / "README.md").read_text(),
    long_description_content_type="text/markdown",
    python_requires=">=3.9",
    install_requires=["numpy"],
    extras_require={"gis": ["shapely"], "plot": ["matplotlib"]},
    packages=["alphadecomp"],
    package_dir={"alphadecomp": "python/alphadecomp"},
    package_data={"alphadecomp": ["py.typed", "*.pyi"]},
    cmake_args=["-DCMAKE_BUILD_TYPE=Release"],
    zip_safe=False,
)
