"""The scale benchmark's report (run by bench/scale.sh with /usr/bin/python3).

Reads OUTDIR/stages.jsonl (one line per scale_bench run), OUTDIR/cli.jsonl
(command-line runs) and OUTDIR/machine.txt; prints the table; with --svg
writes the log-log plot of CPU time against vertices per stage and family;
with --markdown replaces the block between the scale markers of that file
with the slopes, the growth ratios and the table.

    /usr/bin/python3 bench/scale_report.py OUTDIR [--svg FILE] [--markdown FILE]
"""
import argparse
import json
import math
import os
import sys

# The stages of the paper preset's run, in pipeline order, as scale_bench
# names them, then the natural preset's (the default) own cut stage, which
# replaces candidates..fallback there; "check" (only with --check) is
# reported beside them. "total" is the paper preset's run.
STAGES = [
    ("normalize", "normalize"),
    ("medial", "medial axis"),
    ("bridges", "bridges (8 alpha)"),
    ("features", "pockets, hierarchy"),
    ("candidates", "P~, CDT, proper"),
    ("rejection", "early rejection"),
    ("cut_sets", "cut sets, conflicts"),
    ("selection", "selection (DP)"),
    ("fallback", "fallbacks"),
    ("split", "split"),
    ("write", "write JSON"),
    ("part_cuts", "part cuts (natural)"),
]
NOT_IN_TOTAL = {"part_cuts"}
BEGIN = "<!-- scale:begin (written by bench/scale.sh; edits here are overwritten) -->"
END = "<!-- scale:end -->"
MIN_MS = 1.0  # times below this are too noisy to fit


def load(path):
    rows = []
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                line = line.strip()
                if line.startswith("{"):
                    rows.append(json.loads(line))
    return rows


def total_ms(row):
    return sum(row["stages"][k]["cpu_ms"] for k, _ in STAGES if k in row["stages"] and k not in NOT_IN_TOTAL)


def slope(points):
    """Least-squares slope of log t against log n, or None."""
    pts = [(math.log(n), math.log(t)) for n, t in points if t >= MIN_MS and n > 0]
    if len(pts) < 2:
        return None
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    if sxx == 0:
        return None
    return sum((x - mx) * (y - my) for x, y in pts) / sxx


def fmt_ms(v):
    if v is None:
        return "-"
    if v >= 100:
        return "%.0f" % v
    if v >= 10:
        return "%.1f" % v
    return "%.2f" % v


def table(stages, cli):
    by_cli = {(c["family"], c["n"]): c for c in cli}
    head = ["family", "n", "vertices", "holes"] + [k for k, _ in STAGES] + [
        "total", "check", "RSS MB", "RSS B/vertex", "tool wall s", "tool RSS MB"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in stages:
        c = by_cli.get((r["family"], r["n"]), {})
        if not r.get("stages"):
            cells = [r["family"], str(r["n"]), "-", "-"] + ["-"] * (len(head) - 4)
        else:
            v = r["vertices"]
            rss = r["peak_rss_kb"] * 1024
            cells = [r["family"], str(r["n"]), str(v), str(r["holes"])]
            cells += [fmt_ms(r["stages"][k]["cpu_ms"]) if k in r["stages"] else "-" for k, _ in STAGES]
            cells += [fmt_ms(total_ms(r)), fmt_ms(r["stages"]["check"]["cpu_ms"]),
                      "%.0f" % (rss / 2**20), "%.0f" % (rss / v)]
        wall = c.get("wall_s")
        cells += ["-" if wall is None else "%.2f" % wall,
                  "-" if wall is None else "%.0f" % (c["peak_rss_kb"] / 1024)]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def families(stages):
    out = []
    for r in stages:
        if r["family"] not in out:
            out.append(r["family"])
    return out


def series(stages, family, key):
    pts = []
    for r in stages:
        if r["family"] != family or not r.get("stages"):
            continue
        t = total_ms(r) if key == "total" else r["stages"].get(key, {}).get("cpu_ms")
        if t is not None:
            pts.append((r["vertices"], t))
    return sorted(pts)


def slopes_table(stages):
    fams = families(stages)
    keys = [k for k, _ in STAGES] + ["total"]
    lines = ["| stage | " + " | ".join(fams) + " |", "|---|" + "---|" * len(fams)]
    for k in keys:
        label = dict(STAGES).get(k, "**total** (paper preset)")
        cells = []
        for f in fams:
            s = slope(series(stages, f, k))
            cells.append("-" if s is None else "%.2f" % s)
        lines.append("| " + label + " | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def growth(stages):
    """Ratios of the total CPU time from one size to the next, per family."""
    lines = []
    for f in families(stages):
        pts = series(stages, f, "total")
        steps = []
        for (n0, t0), (n1, t1) in zip(pts, pts[1:]):
            steps.append("%d -> %d vertices: %.1fx" % (n0, n1, t1 / t0 if t0 > 0 else float("nan")))
        if steps:
            lines.append("- %s: %s" % (f, "; ".join(steps)))
    return "\n".join(lines)


def tool_growth(cli):
    """Ratios of the command-line tool's whole-process wall and CPU time from one size to the next."""
    lines = []
    fams = []
    for c in cli:
        if c["family"] not in fams and c["family"] not in ("mask-2000x2000", "random-ring-2000"):
            fams.append(c["family"])
    for f in fams:
        pts = sorted((c["n"], c["wall_s"], c["cpu_s"]) for c in cli
                     if c["family"] == f and c.get("wall_s") is not None)
        steps = []
        for (n0, w0, c0), (n1, w1, c1) in zip(pts, pts[1:]):
            if w0 > 0 and c0 > 0:
                steps.append("%d -> %d: wall %.1fx, CPU %.1fx" % (n0, n1, w1 / w0, c1 / c0))
        if steps:
            lines.append("- %s: %s" % (f, "; ".join(steps)))
    return "\n".join(lines)


def plot(stages, path):
    import matplotlib
    matplotlib.use("Agg")
    matplotlib.rcParams["svg.fonttype"] = "none"  # text as text: a smaller file
    import matplotlib.pyplot as plt

    fams = families(stages)
    cols = min(3, len(fams))
    rows = (len(fams) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 4 * rows), squeeze=False)
    for i, f in enumerate(fams):
        ax = axes[i // cols][i % cols]
        for k, label in STAGES + [("total", "total")]:
            pts = [(n, t) for n, t in series(stages, f, k) if t > 0]
            if len(pts) < 2:
                continue
            s = slope(pts)
            name = "%s (%s)" % (label, "-" if s is None else "%.2f" % s)
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", markersize=3,
                    linewidth=2.5 if k == "total" else 1, color="black" if k == "total" else None, label=name)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(f)
        ax.set_xlabel("vertices")
        ax.set_ylabel("CPU ms")
        ax.grid(True, which="both", linewidth=0.3)
        ax.legend(fontsize=6, loc="upper left")
    for j in range(len(fams), rows * cols):
        axes[j // cols][j % cols].axis("off")
    fig.suptitle("alphadecomp stages against input size (slopes of the log-log fit in brackets)", fontsize=10)
    fig.tight_layout()
    # Deterministic SVG: no date, fixed ids.
    matplotlib.rcParams["svg.hashsalt"] = "alphadecomp"
    fig.savefig(path, format="svg", metadata={"Date": None})


def markdown(stages, cli, machine, svg, path):
    with open(path) as f:
        text = f.read()
    if BEGIN not in text or END not in text:
        sys.exit("scale_report: %s has no scale markers" % path)
    rel = os.path.relpath(svg, os.path.dirname(path)) if svg else None
    parts = [BEGIN, ""]
    parts.append("Measured %s. CPU time of each stage (process CPU, so that the other builds on the machine "
                 "matter less than for wall time), one process per input; tool wall time and peak RSS from "
                 "`/usr/bin/time` on `alphadecomp decompose INPUT -o /dev/null`." % machine)
    parts.append("")
    if rel:
        parts.append("![time against input size per stage](%s)" % rel)
        parts.append("")
    parts.append("Slopes of log(CPU time) against log(vertices), least squares over the sizes where the stage "
                 "takes at least %g ms (1 is linear; O(n log n) fits at about 1.1 over 1k-1M):" % MIN_MS)
    parts.append("")
    parts.append(slopes_table(stages))
    parts.append("")
    parts.append("Growth of the total CPU time (target: at most 15x per tenfold size for the star, the comb "
                 "and the spiral):")
    parts.append("")
    parts.append(growth(stages))
    parts.append("")
    tool = tool_growth(cli)
    if tool:
        parts.append("Growth of the whole process, the command-line tool with the defaults (the issue's measure; "
                     "sizes below 10k take a few tens of ms, mostly start-up):")
        parts.append("")
        parts.append(tool)
        parts.append("")
    parts.append(table(stages, cli))
    others = [c for c in cli if c["family"] in ("mask-2000x2000", "random-ring-2000")]
    if others:
        parts.append("")
        for c in others:
            wall = "did not finish" if c.get("wall_s") is None else "%.2f s wall, %.0f MB peak RSS" % (
                c["wall_s"], c["peak_rss_kb"] / 1024)
            parts.append("- %s, whole tool: %s" % (c["family"], wall))
    parts += ["", END]
    a = text.index(BEGIN)
    b = text.index(END) + len(END)
    with open(path, "w") as f:
        f.write(text[:a] + "\n".join(parts) + text[b:])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdir")
    ap.add_argument("--svg")
    ap.add_argument("--markdown")
    a = ap.parse_args()
    stages = load(os.path.join(a.outdir, "stages.jsonl"))
    cli = load(os.path.join(a.outdir, "cli.jsonl"))
    machine = ""
    if os.path.exists(os.path.join(a.outdir, "machine.txt")):
        with open(os.path.join(a.outdir, "machine.txt")) as f:
            machine = f.read().strip()
    print(table(stages, cli))
    print()
    print(slopes_table(stages))
    print()
    print(growth(stages))
    print()
    print(tool_growth(cli))
    for c in cli:
        if c["family"] in ("mask-2000x2000", "random-ring-2000"):
            print("%s: %s" % (c["family"], "did not finish" if c.get("wall_s") is None else
                              "%.2f s wall, %.0f MB" % (c["wall_s"], c["peak_rss_kb"] / 1024)))
    if a.svg:
        plot(stages, a.svg)
    if a.markdown:
        markdown(stages, cli, machine, a.svg, a.markdown)


if __name__ == "__main__":
    main()
