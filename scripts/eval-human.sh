#!/usr/bin/env bash
# Agreement with human decompositions, by 2-fold class-level cross-validation
# on the dev split of the 2D Shape Structure Dataset, scored by gt_eval.py.
#
#   scripts/eval-human.sh [CLI] [-o OUT_DIR]
#
# The classes of the split, sorted by name (byte order), alternate between
# two fixed halves: A (1st, 3rd, ...) and B (2nd, 4th, ...). For each half the
# natural preset's part-cut options are chosen on that half alone from the
# grid $GRID (among the settings whose GCE is <= 0.07 and whose parts_big is
# within 25% of people's, or all of them if none is, those within 0.01 of the
# best RI; of these the one with the fewest parts per shape), then scored on
# the other half. The held-out figure is the mean of the two held-out
# halves. The paper preset, ACD2D (--method acd, tau 0.05 D), one part, people
# (leave-one-out) and the majority vote are scored on the same halves.
#
# Environment: ALPHADECOMP_DATA (default ../shared/data), GT_EVAL (default
# ../shared/tools/gt_eval.py), PYTHON (an interpreter with numpy; default
# /usr/bin/python3), JOBS (default 2), GRID (settings separated by spaces, each
# a comma-separated list of option=value, e.g. "min-strength=0.3,min-part-area=0.02";
# the default is below).
# Writes OUT_DIR/report.json (gt_eval's report), OUT_DIR/cv.json and prints
# the table of docs/results.md. Skips (exit 0) when the split is absent.
set -euo pipefail
# Paths the caller names in the environment are relative to the caller, not to the repository.
if [ -n "${ALPHADECOMP_DATA:-}" ]; then ALPHADECOMP_DATA=$(realpath -m -- "$ALPHADECOMP_DATA"); fi
if [ -n "${GT_EVAL:-}" ]; then GT_EVAL=$(realpath -m -- "$GT_EVAL"); fi
cd "$(dirname "$0")/.."
cli=build/alphadecomp
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    -o) out=${2:?-o needs a directory}; shift 2 ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
    *) cli=$1; shift ;;
  esac
done
data=${ALPHADECOMP_DATA:-../shared/data}
split=$data/shape-structure
gt_eval=${GT_EVAL:-../shared/tools/gt_eval.py}
python=${PYTHON:-/usr/bin/python3}
jobs=${JOBS:-2}
default_grid=""
for s in 0.2 0.25 0.3; do
  for a in 0 0.01 0.02 0.04; do default_grid+="min-strength=$s,min-part-area=$a "; done
done
grid=${GRID:-$default_grid}
if [ ! -d "$split/Shapes" ]; then
  echo "eval-human: $split not found; skipped" >&2
  exit 0
fi
[ -f "$gt_eval" ] || { echo "eval-human: $gt_eval not found" >&2; exit 2; }
[ -x "$cli" ] || { echo "eval-human: $cli is not an executable" >&2; exit 2; }
if [ -z "$out" ]; then
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi
mkdir -p "$out"

# Decompositions, written where gt_eval reads them (DIR/<label>/<shape>.json).
"$cli" eval --dataset "$split" --method alpha,acd --preset paper --baseline one-part -j "$jobs" --no-timing \
  -o "$out/base.eval.json" --parts "$out/base" 2>/dev/null
candidates=(--candidates "paper=$out/base/paper" --candidates "acd=$out/base/acd")
i=0
for s in $grid; do
  i=$((i + 1))
  options=()
  IFS=, read -ra pairs <<<"$s"
  for kv in "${pairs[@]}"; do options+=("--${kv%%=*}" "${kv#*=}"); done
  "$cli" eval --dataset "$split" --method alpha --preset natural "${options[@]}" --baseline one-part \
    -j "$jobs" --no-timing -o "$out/natural-$i.eval.json" --parts "$out/natural-$i" 2>/dev/null
  # gt_eval splits LABEL=DIR at the last '=': the label is the setting's number.
  candidates+=(--candidates "natural-$i=$out/natural-$i/natural")
done
"$python" "$gt_eval" --split "$split" "${candidates[@]}" --baseline one-part,human,majority -q -o "$out/report.json"

"$python" - "$out/report.json" "$out/cv.json" $grid <<'EOF'
import json, re, sys
report_path, cv_path, grid = sys.argv[1], sys.argv[2], sys.argv[3:]
label = {s: "natural-%d" % (i + 1) for i, s in enumerate(grid)}
methods = json.load(open(report_path))["methods"]
per_shape = {label: m["per_shape"] for label, m in methods.items()}
# A class is the shape's name without its trailing -<digits> (the singletons
# without one are each their own class; gt_eval lumps them as "extra").
cls = {name: re.sub(r"-[0-9]+$", "", name) for name in per_shape["human"]}
classes = sorted(set(cls.values()))
half = {c: "AB"[i % 2] for i, c in enumerate(classes)}
RI_TOLERANCE = 0.01
KEYS = ("ri", "gce", "parts_big", "parts")

def mean(label, h, key):
    v = [s[key] for name, s in per_shape[label].items() if half[cls[name]] == h]
    return sum(v) / len(v)

def scores(label, h):
    return {k: mean(label, h, k) for k in KEYS}

def choose(h):
    people = mean("human", h, "parts_big")
    rows = [(s, scores(label[s], h)) for s in grid]
    ok = [r for r in rows if r[1]["gce"] <= 0.07 and abs(r[1]["parts_big"] / people - 1) <= 0.25] or rows
    # Parsimony: of the settings within RI_TOLERANCE of the best RI, the one
    # with the fewest parts per shape (slivers count), so that agreement that
    # is no better does not buy slivers.
    best = max(r[1]["ri"] for r in ok)
    near = [r for r in ok if r[1]["ri"] >= best - RI_TOLERANCE]
    return min(near, key=lambda r: (r[1]["parts"], -r[1]["ri"], r[0]))[0]

def fmt(v):
    return "%.3f" % v

cv = {"halves": {h: [c for c in classes if half[c] == h] for h in "AB"}, "grid": grid}
chosen = {h: choose(h) for h in "AB"}  # chosen on h, scored on the other half
held = {k: (mean(label[chosen["A"]], "B", k) + mean(label[chosen["B"]], "A", k)) / 2 for k in KEYS}
cv["chosen_on"] = chosen
cv["held_out"] = held
rows = [("natural, held out (chosen on the other half)", held)]
for method, name in (("paper", "paper (alpha-decomposition, defaults)"), ("acd", "ACD2D (tau 0.05 D)"),
                    ("one-part", "one part"), ("human", "people (leave-one-out)"), ("majority", "majority vote")):
    rows.append((name, {k: (mean(method, "A", k) + mean(method, "B", k)) / 2 for k in KEYS}))
cv["rows"] = {name: r for name, r in rows}
cv["grid_scores"] = {s: {h: scores(label[s], h) for h in "AB"} for s in grid}
json.dump(cv, open(cv_path, "w"), indent=1, sort_keys=True)
print("halves: A = %d classes, B = %d classes" % (len(cv["halves"]["A"]), len(cv["halves"]["B"])))
print("chosen on A: %s (scored on B); chosen on B: %s (scored on A)" % (chosen["A"], chosen["B"]))
print()
print("| method | RI | GCE | parts_big | parts |")
print("|---|---|---|---|---|")
for name, r in rows:
    print("| %s | %s | %s | %.2f | %.2f |" % (name, fmt(r["ri"]), fmt(r["gce"]), r["parts_big"], r["parts"]))
print()
print("| setting | RI A | GCE A | parts_big A | parts A | RI B | GCE B | parts_big B | parts B |")
print("|---|---|---|---|---|---|---|---|---|")
for s in grid:
    a, b = cv["grid_scores"][s]["A"], cv["grid_scores"][s]["B"]
    print("| %s | %s | %s | %.2f | %.2f | %s | %s | %.2f | %.2f |" % (
        s, fmt(a["ri"]), fmt(a["gce"]), a["parts_big"], a["parts"], fmt(b["ri"]), fmt(b["gce"]), b["parts_big"], b["parts"]))
EOF
