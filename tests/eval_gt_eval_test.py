#!/usr/bin/python3
"""`alphadecomp eval` against gt_eval.py on a split: the same figures.

  eval_gt_eval_test.py ALPHADECOMP_CLI GT_EVAL SPLIT_DIR OUT_DIR [eval options...]

Runs `alphadecomp eval --parts` on the split (alpha under every preset, and
ACD), then gt_eval.py on the decompositions it wrote, with the three
baselines, and compares every method's overall means and every shape's
figures (RI, GCE, LCE, part counts, misses, ...) to 1e-6, the data issues
and the skipped shapes. Also checks that the gallery lists every scored shape
once, sorted by RI, and prints its size. Exits 77 (skipped) without the
split, gt_eval.py or numpy.
"""
import json
import os
import subprocess
import sys
import time

TOL = 1e-6
# Keys that differ by design: gt_eval's candidate folders vs eval's own runs.
NOT_COMPARED = {"kind", "source", "params"}


def skip(why):
    print(f"eval_gt_eval_test: {why}; skipping")
    sys.exit(77)


def fail(why):
    print(f"eval_gt_eval_test: FAIL: {why}", file=sys.stderr)
    sys.exit(1)


def close(a, b):
    if isinstance(a, bool) or isinstance(b, bool):
        return a == b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return abs(a - b) <= TOL
    return a == b


def compare_block(where, ours, theirs, problems):
    for k in sorted(set(ours) | set(theirs)):
        if k not in ours or k not in theirs:
            problems.append(f"{where}: key {k!r} only in {'eval' if k in ours else 'gt_eval'}")
        elif not close(ours[k], theirs[k]):
            problems.append(f"{where}: {k} eval {ours[k]!r} gt_eval {theirs[k]!r}")


def main():
    if len(sys.argv) < 5:
        fail("usage: eval_gt_eval_test.py CLI GT_EVAL SPLIT OUT [eval options]")
    cli, gt_eval, split, out = sys.argv[1:5]
    extra = sys.argv[5:]
    if not os.path.isdir(os.path.join(split, "Shapes")):
        skip(f"{split}/Shapes not found")
    if not os.path.isfile(gt_eval):
        skip(f"{gt_eval} not found")
    try:
        import numpy  # noqa: F401  (gt_eval's only dependency)
    except ImportError:
        skip("numpy is not installed for " + sys.executable)
    os.makedirs(out, exist_ok=True)
    parts = os.path.join(out, "parts")
    ours_path = os.path.join(out, "eval.json")
    html_path = os.path.join(out, "eval.html")
    theirs_path = os.path.join(out, "gt_eval.json")

    t0 = time.time()
    run = subprocess.run([cli, "eval", "--dataset", split, "--method", "alpha,acd", "--parts", parts,
                          "-o", ours_path, "--html", html_path, "--no-timing", "-j", "2"] + extra,
                         capture_output=True, text=True)
    if run.returncode != 0:
        fail(f"alphadecomp eval exited {run.returncode}: {run.stderr}")
    t1 = time.time()
    with open(ours_path) as f:
        ours = json.load(f)
    labels = [m for m, r in ours["methods"].items() if r["kind"] == "decomposition"]
    cmd = [sys.executable, gt_eval, "--split", split, "--baseline", "one-part,human,majority", "-q", "-o", theirs_path]
    for label in labels:
        cmd += ["--candidates", f"{label}={os.path.join(parts, label)}"]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        fail(f"gt_eval exited {run.returncode}: {run.stderr}")
    t2 = time.time()
    with open(theirs_path) as f:
        theirs = json.load(f)

    problems = []
    if ours["n_shapes_listed"] != theirs["n_shapes_listed"]:
        problems.append(f"shapes listed: eval {ours['n_shapes_listed']} gt_eval {theirs['n_shapes_listed']}")
    # Data issues: the same kinds and shapes (the wording of JSON errors differs).
    oi, ti = ours["data_issues"], theirs["data_issues"]
    for kind in sorted(set(oi) | set(ti)):
        def names(v):
            return sorted(v) if isinstance(v, dict) else sorted(x.split(":")[0] for x in v)
        if names(oi.get(kind, [])) != names(ti.get(kind, [])):
            problems.append(f"data issue {kind}: eval {names(oi.get(kind, []))} gt_eval {names(ti.get(kind, []))}")
    if sorted(ours["methods"]) != sorted(theirs["methods"]):
        problems.append(f"methods: eval {sorted(ours['methods'])} gt_eval {sorted(theirs['methods'])}")
    for label in sorted(set(ours["methods"]) & set(theirs["methods"])):
        o, t = ours["methods"][label], theirs["methods"][label]
        # A shape eval could not decompose has no candidate file: gt_eval calls it missing.
        failed = sorted(x.split(":")[0] for x in o["skipped"].get("failed", []))
        if failed != sorted(t["skipped"].get("missing_candidate", [])):
            problems.append(f"[{label}] failed {failed} vs missing {t['skipped'].get('missing_candidate')}")
        for kind in set(o["skipped"]) | set(t["skipped"]):
            if kind not in ("failed", "missing_candidate") and o["skipped"].get(kind) != t["skipped"].get(kind):
                problems.append(f"[{label}] skipped {kind}: eval {o['skipped'].get(kind)} gt_eval {t['skipped'].get(kind)}")
        compare_block(f"[{label}] summary", o["summary"], t["summary"], problems)
        if sorted(o["per_class"]) != sorted(t["per_class"]):
            problems.append(f"[{label}] classes differ")
        for cls in sorted(set(o["per_class"]) & set(t["per_class"])):
            compare_block(f"[{label}] class {cls}", o["per_class"][cls], t["per_class"][cls], problems)
        if sorted(o["per_shape"]) != sorted(t["per_shape"]):
            problems.append(f"[{label}] scored shapes differ")
        for name in sorted(set(o["per_shape"]) & set(t["per_shape"])):
            compare_block(f"[{label}] {name}", o["per_shape"][name], t["per_shape"][name], problems)
        print(f"{label:<10} {o['summary']['n_shapes']:4d} shapes  RI {o['summary']['ri']:.6f} / {t['summary']['ri']:.6f}"
              f"  GCE {o['summary']['gce']:.6f} / {t['summary']['gce']:.6f}  LCE {o['summary']['lce']:.6f} /"
              f" {t['summary']['lce']:.6f}  parts_big {o['summary']['parts_big']:.4f} / {t['summary']['parts_big']:.4f}"
              "  (eval / gt_eval)")

    # The gallery: every scored shape once, sorted by RI from the worst up.
    with open(html_path, encoding="utf-8") as f:
        page = f.read()
    ris = [float(x.split('"')[0]) for x in page.split('class="shape" id="shape-')[1:]
           for x in [x.split('data-ri="', 1)[1]]]
    scored = len(ours["methods"][labels[-1]]["per_shape"]) + len(ours["methods"][labels[-1]]["skipped"].get("failed", []))
    if len(ris) != scored:
        problems.append(f"gallery shows {len(ris)} shapes, {scored} were scored")
    if ris != sorted(ris):
        problems.append("gallery is not sorted by RI")
    print(f"gallery: {len(ris)} shapes, {len(page.encode('utf-8')) / 1e6:.2f} MB; eval {t1 - t0:.1f} s, gt_eval {t2 - t1:.1f} s")

    if problems:
        for p in problems[:40]:
            print("  " + p, file=sys.stderr)
        fail(f"{len(problems)} differences between alphadecomp eval and gt_eval")
    print("eval_gt_eval_test: ok")


if __name__ == "__main__":
    main()
