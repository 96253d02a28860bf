"""Interleaved timing of alphadecomp against ACD2D (see acd2d.sh).

Every shape runs in a fresh process for every program, RUNS times; the
programs take turns shape by shape, and their order rotates, so that a change
of machine load hits them alike. Per shape, the median over the runs is kept.
Prints a Markdown table per class: median and max of the decomposition time
and of the whole process (wall clock, CPU), for each program, and the ratios.
alphadecomp's decomposition time is its timing_ms.total, which includes the
load stages (read, trace, normalize, mec) that ACD2D's driver runs outside its
timed part; the decomposition table therefore also has alphadecomp's pipeline
stages alone (total minus those), which compare like for like with ACD2D's
addPolygon + decomposeAll.
"""
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time


def run(argv, out_path):
    """Runs argv, returns (wall ms, CPU ms of the child, stdout)."""
    r, w = os.pipe()
    start = time.perf_counter_ns()
    pid = os.posix_spawn(argv[0], argv, os.environ,
                         file_actions=[(os.POSIX_SPAWN_DUP2, w, 1),
                                       (os.POSIX_SPAWN_CLOSE, r)])
    os.close(w)
    with os.fdopen(r) as f:
        text = f.read()
    _, status, usage = os.wait4(pid, 0)
    wall = (time.perf_counter_ns() - start) / 1e6
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"interleave: {' '.join(argv)} failed")
    return wall, (usage.ru_utime + usage.ru_stime) * 1e3, text


LOAD_STAGES = ("read", "trace", "normalize", "mec")


def alphadecomp_run(cli, path, out):
    """(wall, CPU, timing_ms.total, components, total minus the load stages)."""
    wall, cpu, _ = run([cli, "decompose", path, "-o", out], out)
    with open(out) as f:
        report = json.load(f)
    timing = report["timing_ms"]
    pipeline = timing["total"] - sum(timing.get(k, 0.0) for k in LOAD_STAGES)
    return wall, cpu, timing["total"], len(report["components"]), pipeline


def acd2d_run(driver, path, diameter, out):
    """The same fields; its decomposition is only addPolygon + decomposeAll."""
    wall, cpu, text = run([driver, path, repr(diameter), out], out)
    fields = dict(kv.split("=") for kv in text.split())
    decompose = float(fields["decompose_ms"])
    return wall, cpu, decompose, int(fields["components"]), decompose


def main():
    runs, driver, data = int(sys.argv[1]), sys.argv[2], sys.argv[3]
    clis = sys.argv[4:]  # label=path
    programs = [("ACD2D", None)] + [tuple(c.split("=", 1)) for c in clis]
    files = sorted(f for f in os.listdir(data) if f.endswith(".poly"))
    tmp = tempfile.mkdtemp(prefix="peers-")
    triangle = os.path.join(tmp, "triangle.poly")
    with open(triangle, "w") as f:
        f.write("1\n3 out\n0 0\n100 0\n0 100\n1 2 3\n")
    paths = [os.path.join(data, f) for f in files] + [triangle]
    first_cli = programs[1][1]
    diameter = {}
    for p in paths:
        info = json.loads(subprocess.run([first_cli, "info", p], check=True,
                                         capture_output=True, text=True).stdout)
        diameter[p] = info["diameter"]

    load_before = os.getloadavg()
    samples = {(name, p): [] for name, _ in programs for p in paths}
    for k in range(runs):
        for i, p in enumerate(paths):
            shift = (i + k) % len(programs)
            for name, cli in programs[shift:] + programs[:shift]:
                out = os.path.join(tmp, "out")
                if cli is None:
                    s = acd2d_run(driver, p, diameter[p], out)
                else:
                    s = alphadecomp_run(cli, p, out)
                samples[(name, p)].append(s)
    load_after = os.getloadavg()

    def med(name, p, field):
        return statistics.median(s[field] for s in samples[(name, p)])

    names = [n for n, _ in programs]
    classes = sorted({f.rsplit("-", 1)[0] for f in files})
    print(f"Machine: {platform.node()}, {os.cpu_count()} cores, "
          f"{cpu_model()}; load average {load_before[0]:.1f} before, "
          f"{load_after[0]:.1f} after; {runs} runs per shape and program, "
          f"per-shape medians.\n")
    for title, field in (("decomposition (ms; alphadecomp: timing_ms.total, which includes "
                          "read, normalize and mec, and its pipeline stages alone; ACD2D: "
                          "addPolygon + decomposeAll)", 2),
                         ("whole process, wall clock (ms)", 0),
                         ("whole process, CPU (ms)", 1)):
        print(f"**{title}**\n")
        # In the decomposition table each alphadecomp has two columns
        # (fields 2 and 4): its total, then its pipeline stages alone.
        columns = [("ACD2D", field, "ACD2D")]
        for n in names[1:]:
            columns.append((n, field, f"{n} total" if field == 2 else n))
            if field == 2:
                columns.append((n, 4, f"{n} pipeline stages"))
        head = ["class", "shapes"]
        for _, _, label in columns:
            head += [f"{label} median", f"{label} max"]
        for _, _, label in columns[1:]:
            head += [f"{label} / ACD2D, median of per-shape ratios"]
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        for c in classes + ["all"]:
            group = [os.path.join(data, f) for f in files
                     if c == "all" or f.rsplit("-", 1)[0] == c]
            row = [c, str(len(group))]
            for n, f, _ in columns:
                v = [med(n, p, f) for p in group]
                row += [f"{statistics.median(v):.2f}", f"{max(v):.2f}"]
            for n, f, _ in columns[1:]:
                ratios = [med(n, p, f) / med("ACD2D", p, field) for p in group]
                row.append(f"**{statistics.median(ratios):.2f}×**")
            print("| " + " | ".join(row) + " |")
        if field != 2:
            row = ["triangle (start-up)", "1"]
            for n in names:
                v = med(n, triangle, field)
                row += [f"{v:.2f}", f"{v:.2f}"]
            for n in names[1:]:
                row.append(f"{med(n, triangle, field) / med('ACD2D', triangle, field):.2f}×")
            print("| " + " | ".join(row) + " |")
        print()
    print("**components, mean per shape**: " + ", ".join(
        f"{n} {statistics.mean(samples[(n, os.path.join(data, f))][0][3] for f in files):.2f}"
        for n in names))


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


if __name__ == "__main__":
    main()
