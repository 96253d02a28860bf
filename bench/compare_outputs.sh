#!/usr/bin/env bash
# Byte-identity of `decompose --no-timing` between two builds on the shared
# data: the 1400 MPEG-7 silhouettes and the ACD2D polygons (every .poly under
# acd2d/, .poly and .ply). Extra arguments go to both runs (e.g. --tau 0.002).
#
#   bench/compare_outputs.sh REFERENCE_CLI CANDIDATE_CLI OUTDIR [decompose options...]
#
# Writes OUTDIR/ref/<name>.json, OUTDIR/new/<name>.json and OUTDIR/differ.txt
# (the names whose outputs differ). A run that fails leaves its exit code and
# message in place of the JSON, so it shows as a difference. Exits 0 when
# nothing differs, 1 otherwise; skips (exit 0) without the data folder.
# REUSE_REF=1 keeps reference outputs already in OUTDIR/ref.
set -euo pipefail
if [[ $# -lt 3 ]]; then
  echo "usage: $0 REFERENCE_CLI CANDIDATE_CLI OUTDIR [decompose options...]" >&2
  exit 2
fi
ref=$(realpath "$1") new=$(realpath "$2") out=$3
shift 3
data=${ALPHADECOMP_DATA:-$(cd "$(dirname "$0")/.." && pwd)/../shared/data}
if [[ ! -d $data/mpeg7 || ! -d $data/acd2d ]]; then
  echo "compare_outputs: no data folder at $data; skipped" >&2
  exit 0
fi
mkdir -p "$out/ref" "$out/new"
one() {  # input: runs both builds on it
  local in=$1 name
  name=$(basename "${in%.*}")
  [[ $in == */acd2d/* ]] && name=acd2d-$name
  for side in ref new; do
    local cli=$ref o=$out/ref/$name.json
    [[ $side == new ]] && cli=$new o=$out/new/$name.json
    [[ $side == ref && -n ${REUSE_REF:-} && -s $o ]] && continue
    if ! "$cli" decompose "$in" --no-timing -o "$o" "${opts[@]}" 2>"$o.err"; then
      echo "exit $?: $(head -c 300 "$o.err")" >"$o"
    fi
    rm -f "$o.err"
  done
}
opts=("$@")
export ref new out
export -f one
quoted=""
[[ $# -gt 0 ]] && quoted=$(printf '%q ' "$@")
{ ls "$data"/mpeg7/*.gif; find "$data/acd2d" -type f \( -name '*.poly' -o -name '*.ply' \) | sort; } |
  xargs -d '\n' -P 2 -I{} bash -c "opts=($quoted); one {}"
: >"$out/differ.txt"
for f in "$out"/ref/*.json; do
  cmp -s "$f" "$out/new/$(basename "$f")" || basename "${f%.json}" >>"$out/differ.txt"
done
total=$(ls "$out"/ref/*.json | wc -l)
differ=$(wc -l <"$out/differ.txt")
echo "compare_outputs: $((total - differ)) of $total byte-identical ($out/differ.txt lists the rest)"
[[ $differ -eq 0 ]]
