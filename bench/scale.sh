#!/usr/bin/env bash
# The scale benchmark: every stage on generated shapes of growing
# size, each in its own process (build/scale_bench), and the command-line tool
# on the same inputs as a user runs it; then the table, the log-log plot
# (docs/scale.svg) and the fitted slopes (docs/performance.md, between the
# scale markers), by bench/scale_report.py.
#
#   bench/scale.sh [-b BUILD] [-o OUTDIR] [-n "1000 10000 100000 1000000"]
#                  [-f FAMILIES] [-t SECONDS] [-c MAX_N] [--no-cli] [--no-docs]
#
# -t bounds each run (default 1800 s); a run that exceeds it shows as "-".
# -c runs the command-line tool only up to MAX_N vertices (normalize() of a
# build whose normalisation is quadratic takes minutes beyond 10k). --no-cli
# skips the command-line runs (whole process: reading, normalize(),
# the pipeline, writing); --no-docs only prints the table. Needs the build's
# scale_bench and alphadecomp, GNU time (/usr/bin/time) and /usr/bin/python3
# with matplotlib (python3-matplotlib).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build
out=/tmp/alphadecomp-scale
sizes="1000 10000 100000 1000000"
families="star star-holes spiral spiral-holes comb comb-holes blob blob-holes"
limit=1800
cli=1
cli_max=0
docs=1
while [[ $# -gt 0 ]]; do
  case $1 in
    -b) build=$2; shift 2 ;;
    -o) out=$2; shift 2 ;;
    -n) sizes=$2; shift 2 ;;
    -f) families=$2; shift 2 ;;
    -t) limit=$2; shift 2 ;;
    -c) cli_max=$2; shift 2 ;;
    --no-cli) cli=0; shift ;;
    --no-docs) docs=0; shift ;;
    *) echo "usage: $0 [-b BUILD] [-o OUTDIR] [-n SIZES] [-f FAMILIES] [-t SECONDS] [-c MAX_N] [--no-cli] [--no-docs]" >&2; exit 2 ;;
  esac
done
bench=$build/scale_bench
tool=$build/alphadecomp
for f in "$bench" "$tool" /usr/bin/time; do
  [[ -x $f ]] || { echo "scale.sh: $f not found (build first)" >&2; exit 2; }
done
mkdir -p "$out/inputs"
: >"$out/stages.jsonl"
: >"$out/cli.jsonl"
echo "machine: $(nproc) cores, $(uptime | sed 's/.*load/load/')" | tee "$out/machine.txt"

# One command-line run: wall and CPU seconds and peak RSS from GNU time.
run_cli() {  # family n input
  local t
  t=$(mktemp)
  if timeout "$limit" /usr/bin/time -f '%e %U %S %M' -o "$t" "$tool" decompose "$3" -o /dev/null 2>/dev/null; then
    read -r wall user sys rss <"$t"
    printf '{"family":"%s","n":%s,"wall_s":%s,"cpu_s":%.2f,"peak_rss_kb":%s}\n' "$1" "$2" "$wall" \
      "$(echo "$user + $sys" | bc)" "$rss" >>"$out/cli.jsonl"
  else
    printf '{"family":"%s","n":%s,"wall_s":null}\n' "$1" "$2" >>"$out/cli.jsonl"
  fi
  rm -f "$t"
}

for family in $families; do
  for n in $sizes; do
    input=$out/inputs/$family-$n.wkt
    echo "== $family $n" >&2
    if ! timeout "$limit" "$bench" "$family" "$n" --write "$input" >>"$out/stages.jsonl"; then
      printf '{"family":"%s","n":%s,"stages":null}\n' "$family" "$n" >>"$out/stages.jsonl"
    fi
    if [[ $cli == 1 && -s $input ]] && ((cli_max == 0 || n <= cli_max)); then run_cli "$family" "$n" "$input"; fi
  done
done

# The absolute targets that are not in the families above: a
# 2000 x 2000 traced mask, and 2000 random points joined into one ring.
if [[ $cli == 1 && $cli_max == 0 ]]; then
  echo "== targets" >&2
  "$bench" mask 2000 --write "$out/inputs/mask-2000.pgm" || true
  [[ -s $out/inputs/mask-2000.pgm ]] && run_cli mask-2000x2000 0 "$out/inputs/mask-2000.pgm"
  "$bench" ring 2000 --write "$out/inputs/ring-2000.wkt" --only-write || true
  [[ -s $out/inputs/ring-2000.wkt ]] && run_cli random-ring-2000 2000 "$out/inputs/ring-2000.wkt"
fi

args=("$out")
[[ $docs == 1 ]] && args+=(--svg "$root/docs/scale.svg" --markdown "$root/docs/performance.md")
/usr/bin/python3 "$root/bench/scale_report.py" "${args[@]}"
