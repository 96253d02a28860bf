#!/usr/bin/env bash
# Runs `decompose --no-timing` (or another subcommand) with two builds of the
# CLI on every input of the shared data (all MPEG-7 images, the MPEG-7
# tracings, the ACD2D polygons, the shape-structure shapes) and lists every
# input whose output or exit code differs. Outputs go to a scratch folder; the
# data is only read.
#
#   scripts/compare-outputs.sh BASE_CLI NEW_CLI [OUTDIR] [-- SUBCOMMAND ARGS...]
#
# e.g. scripts/compare-outputs.sh /tmp/base/build/alphadecomp build/alphadecomp
#      scripts/compare-outputs.sh A B /tmp/cmp -- info
# Exit 0 when every output is byte-identical, 1 otherwise. JOBS (default 2)
# sets the parallelism; DATA the data folder (default ../shared/data).
set -euo pipefail

if [ $# -lt 2 ]; then
  sed -n '2,14p' "$0" >&2
  exit 2
fi
base=$(realpath "$1")
new=$(realpath "$2")
shift 2
if [ $# -gt 0 ] && [ "$1" != "--" ]; then
  out=$1
  shift
else
  out=$(mktemp -d /tmp/compare-outputs.XXXXXX)
fi
cmd=(decompose --no-timing)
if [ "${1:-}" = "--" ]; then
  shift
  cmd=("$@")
fi
root=$(cd "$(dirname "$0")/.." && pwd)
data=${DATA:-$root/../shared/data}
jobs=${JOBS:-2}
if [ ! -d "$data" ]; then
  echo "compare-outputs: no shared data at $data; nothing to compare" >&2
  exit 0
fi

mkdir -p "$out/base" "$out/new"
list="$out/inputs.txt"
{
  find "$data/mpeg7" -maxdepth 1 -name '*.gif' 2>/dev/null | sort
  find "$data/mpeg7-tracings" -maxdepth 1 -name '*.poly' 2>/dev/null | sort
  find "$data/acd2d" -name '*.poly' 2>/dev/null | sort
  find "$data/shape-structure/Shapes" -maxdepth 1 -name '*.json' 2>/dev/null | sort
} > "$list"

# One input: both CLIs, stdout+stderr+exit code into one file each.
run_one() {
  local f=$1 name
  name=$(echo "${f#"$DATA_ROOT"/}" | tr '/' '_')
  for side in base new; do
    local cli=$BASE_CLI
    [ "$side" = new ] && cli=$NEW_CLI
    { "$cli" "${CMD[@]}" "$f" 2>&1; echo "exit $?"; } > "$OUT/$side/$name" || true
  done
}
export -f run_one
export BASE_CLI=$base NEW_CLI=$new OUT=$out DATA_ROOT=$data
export CMD_STR="${cmd[*]}"
# Arrays do not cross `export`; each worker splits the subcommand again.
xargs -a "$list" -P "$jobs" -I{} bash -c 'CMD=($CMD_STR); run_one "$@"' _ {}

total=$(wc -l < "$list")
differ=0
for f in "$out"/base/*; do
  name=$(basename "$f")
  if ! cmp -s "$f" "$out/new/$name"; then
    echo "differs: $name"
    differ=$((differ + 1))
  fi
done
echo "compare-outputs: $total inputs, $differ differ (${cmd[*]}; outputs in $out)"
[ "$differ" -eq 0 ]
