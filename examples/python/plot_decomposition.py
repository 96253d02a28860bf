#!/usr/bin/env python3
"""Plot an alpha-decomposition with matplotlib, in the style of the paper's Figs. 9 and 11-15.

    python3 plot_decomposition.py                      # a built-in sample shape
    python3 plot_decomposition.py Bone-1.gif -o bone.png --tau 0.03
    MPLBACKEND=Agg python3 plot_decomposition.py star  # headless

Each component gets its own colour, the cuts are drawn in black and the
pocket minima as red dots whose size grows with their concavity; the
intolerable ones (concavity > tau) are filled, and those far below tau are left out.
"""
# %% Imports: `pip install .` installs the module; or put <build>/python on PYTHONPATH.
import argparse
import os
import sys

import matplotlib

if not os.environ.get("DISPLAY") and "MPLBACKEND" not in os.environ:
    matplotlib.use("Agg")  # headless: write the file, open no window
import matplotlib.pyplot as plt

import alphadecomp


def load_shape(source):
    """A file path, or the name of a built-in sample shape."""
    if source in alphadecomp.demo_shape_names():
        return alphadecomp.demo_shape(source)
    polygons = alphadecomp.load(source)
    # The largest polygon of the file, by area after normalisation.
    return max(polygons, key=lambda p: alphadecomp.normalize(*p).area)


# %% The picture: result.plot() draws the parts, cuts and minima; a title says what it shows.
def plot(result, ax):
    result.plot(ax)
    ax.set_axis_off()
    t = result.timings
    ax.set_title(f"{len(result.components)} components, {len(result.cuts)} cuts, "
                 f"tau = {result.tau:g}, {t['total']:.1f} ms")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("input", nargs="?", default="animal",
                        help="a .poly/.wkt/.geojson/.json/image file, or a sample name "
                             f"({', '.join(alphadecomp.demo_shape_names())})")
    parser.add_argument("-o", "--output", default="decomposition.png", help="PNG (or any matplotlib format)")
    parser.add_argument("--tau", type=float, default=0.05, help="concavity tolerance, a fraction of D")
    parser.add_argument("--alpha", type=float, nargs=2, default=(0.05, 1.0), metavar=("MIN", "MAX"))
    parser.add_argument("--method", choices=["alpha", "acd"], default="alpha")
    args = parser.parse_args(argv)

    try:
        outer, holes = load_shape(args.input)
        result = alphadecomp.decompose(outer, holes, alpha=tuple(args.alpha), tau=args.tau, method=args.method)
    except alphadecomp.InputError as e:  # the same message the CLI prints
        print(f"plot_decomposition: {e}", file=sys.stderr)
        return 2

    fig, ax = plt.subplots(figsize=(6, 6))
    plot(result, ax)
    fig.savefig(args.output, dpi=120, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
