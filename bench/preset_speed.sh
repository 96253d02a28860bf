#!/usr/bin/env bash
# The natural preset's pipeline time against the paper preset's, side by side:
# the 1400 MPEG-7 images in chunks of 50, each chunk run by `batch --jobs 1`
# with --preset paper and with --preset natural, the order alternating from
# chunk to chunk; prints the median of summary.csv's total_ms for each preset
# and their ratio. Usage: bench/preset_speed.sh [CLI]
set -euo pipefail
# A data folder the caller names is relative to the caller, not to the repository.
if [ -n "${ALPHADECOMP_DATA:-}" ]; then ALPHADECOMP_DATA=$(realpath -m -- "$ALPHADECOMP_DATA"); fi
cd "$(dirname "$0")/.."
cli=${1:-build/alphadecomp}
data=${ALPHADECOMP_DATA:-../shared/data}/mpeg7
[ -d "$data" ] || { echo "preset_speed: $data not found; skipped" >&2; exit 0; }
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
ls "$data"/*.gif | split -l 50 - "$d/chunk."
i=0
for c in "$d"/chunk.*; do
  i=$((i + 1))
  if [ $((i % 2)) -eq 0 ]; then order="paper natural"; else order="natural paper"; fi
  for p in $order; do "$cli" batch "@$c" -o "$d/out-$p-$i" --jobs 1 --no-svg --preset "$p" >/dev/null 2>&1 || true; done
done
uptime
python3 - "$d" <<'PY'
import csv, glob, statistics, sys
t = {}
for p in ("paper", "natural"):
    t[p] = {}
    for f in glob.glob("%s/out-%s-*/summary.csv" % (sys.argv[1], p)):
        for r in csv.DictReader(open(f)):
            if r["ok"] == "1":
                t[p][r["name"]] = (float(r["total_ms"]), int(r["components"]))
common = sorted(set(t["paper"]) & set(t["natural"]))
mp = statistics.median(t["paper"][n][0] for n in common)
mn = statistics.median(t["natural"][n][0] for n in common)
print("shapes: paper %d, natural %d, both %d" % (len(t["paper"]), len(t["natural"]), len(common)))
print("median pipeline ms: paper %.3f, natural %.3f, ratio %.3f" % (mp, mn, mn / mp))
print("mean components: paper %.2f, natural %.2f" % (statistics.mean(t["paper"][n][1] for n in common),
                                                     statistics.mean(t["natural"][n][1] for n in common)))
PY
