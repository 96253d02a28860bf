#!/usr/bin/env bash
# Checks that `--preset paper` reproduces a reference build's defaults byte
# for byte (timings aside): batch over every MPEG-7 image (results.jsonl and
# summary.csv without its time columns), decompose and explore on a sample,
# each with the reference CLI's defaults against ours with --preset paper and
# with no preset at all.
#   scripts/check-paper-preset.sh REFERENCE_CLI [OUR_CLI] [--jobs N]
# REFERENCE_CLI is an alphadecomp built before presets existed (or any build
# whose defaults are the paper's). Exits 0 when everything matches, 1 and the
# first differences otherwise.
set -euo pipefail
# A data folder the caller names is relative to the caller, not to the repository.
if [ -n "${ALPHADECOMP_DATA:-}" ]; then ALPHADECOMP_DATA=$(realpath -m -- "$ALPHADECOMP_DATA"); fi
cd "$(dirname "$0")/.."
ref=${1:?usage: check-paper-preset.sh REFERENCE_CLI [OUR_CLI] [--jobs N]}
ours=${2:-build/alphadecomp}
jobs=2
if [ "${3:-}" = "--jobs" ]; then jobs=$4; fi
data=${ALPHADECOMP_DATA:-../shared/data}/mpeg7
[ -d "$data" ] || { echo "check-paper-preset: $data not found" >&2; exit 2; }
data=$(cd "$data" && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
ls "$data"/*.gif >"$out/all.txt"
echo "check-paper-preset: $(wc -l <"$out/all.txt") images; reference $ref, ours $ours"
status=0
same() {  # label, file a, file b
  if cmp -s "$2" "$3"; then
    echo "  same: $1"
  else
    echo "  DIFFERENT: $1"
    diff <(head -c 100000 "$2") <(head -c 100000 "$3") | head -5
    status=1
  fi
}
untimed_csv() { cut -d, -f1-9,15- "$1"; }

"$ref" batch "@$out/all.txt" -o "$out/ref" --jobs "$jobs" --no-timing --no-svg 2>/dev/null || true
"$ours" batch "@$out/all.txt" -o "$out/paper" --jobs "$jobs" --no-timing --no-svg --preset paper 2>/dev/null || true
"$ours" batch "@$out/all.txt" -o "$out/natural" --jobs "$jobs" --no-timing --no-svg --preset natural 2>/dev/null || true
"$ours" batch "@$out/all.txt" -o "$out/nopreset" --jobs "$jobs" --no-timing --no-svg 2>/dev/null || true
total=$(wc -l <"$out/all.txt")
for d in ref paper natural nopreset; do
  [ "$(wc -l <"$out/$d/results.jsonl")" -eq "$total" ] || { echo "check-paper-preset: $d/results.jsonl is short" >&2; exit 1; }
done
same "batch results.jsonl, --preset paper" "$out/ref/results.jsonl" "$out/paper/results.jsonl"
# natural is the default: no preset gives --preset natural's output.
same "batch results.jsonl, no preset is natural" "$out/natural/results.jsonl" "$out/nopreset/results.jsonl"
same "batch summary.csv without times, --preset paper" <(untimed_csv "$out/ref/summary.csv") <(untimed_csv "$out/paper/summary.csv")
"$ref" batch "@$out/all.txt" -o "$out/ref-acd" --jobs "$jobs" --no-timing --no-svg --method acd 2>/dev/null || true
"$ours" batch "@$out/all.txt" -o "$out/paper-acd" --jobs "$jobs" --no-timing --no-svg --method acd --preset paper 2>/dev/null || true
same "batch --method acd results.jsonl, --preset paper" "$out/ref-acd/results.jsonl" "$out/paper-acd/results.jsonl"

# The single-shape commands on every 50th image, with and without options given.
awk 'NR % 50 == 1' "$out/all.txt" >"$out/sample.txt"
n=0
while read -r f; do
  for opts in "" "--tau 0.1" "--alphas 0.05,0.2,1 --engine convolution" "--alpha-steps 4 --solver exact"; do
    # shellcheck disable=SC2086
    "$ref" decompose "$f" --no-timing $opts >"$out/a.json"
    # shellcheck disable=SC2086
    "$ours" decompose "$f" --no-timing --preset paper $opts >"$out/b.json"
    cmp -s "$out/a.json" "$out/b.json" || { echo "  DIFFERENT: decompose $f $opts"; status=1; }
    n=$((n + 1))
  done
done <"$out/sample.txt"
echo "  decompose: $n runs compared"
head -n 3 "$out/sample.txt" | while read -r f; do
  "$ref" explore "$f" -o "$out/a.html"
  "$ours" explore "$f" -o "$out/b.html" --preset paper
  cmp -s "$out/a.html" "$out/b.html" || { echo "  DIFFERENT: explore $f"; exit 1; }
  echo "  same: explore $(basename "$f")"
done || status=1
[ "$status" = 0 ] && echo "check-paper-preset: ok" || echo "check-paper-preset: FAILED"
exit "$status"
