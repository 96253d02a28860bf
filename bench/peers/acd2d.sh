#!/usr/bin/env bash
# Times alphadecomp against ACD2D (jmlien/acd2d) on the same .poly files,
# interleaved, one fresh process per shape and program, RUNS runs each, and
# prints the per-class table of docs/performance.md.
#
#   ACD2D=/path/to/acd2d bench/peers/acd2d.sh [label=CLI ...]
#
# ACD2D is a checkout of jmlien/acd2d outside this repository where `make lib`
# has been run (it builds libACD2d.*.a; libs/FIST comes with the checkout).
# Without it, the script skips with a message. The CLIs to time default to
# build/alphadecomp; give several (label=path) to compare builds in one run.
# Environment: RUNS (default 3), DATA (default ../shared/data/mpeg7-tracings),
# PYTHON (default /usr/bin/python3).
set -euo pipefail
cd "$(dirname "$0")/../.."
here=bench/peers
if [ -z "${ACD2D:-}" ]; then
  echo "acd2d.sh: skipped: set ACD2D to a checkout of jmlien/acd2d built with 'make lib'" >&2
  exit 0
fi
lib=$(ls "$ACD2D"/libACD2d*.a 2>/dev/null | head -1 || true)
case "$(uname -m)" in x86_64) fist=$ACD2D/libs/FIST/libFIST.linux64.a ;; *) fist=$ACD2D/libs/FIST/libFIST.linux.a ;; esac
[ -f "$fist" ] || fist=
if [ -z "$lib" ] || [ -z "$fist" ]; then
  echo "acd2d.sh: skipped: no libACD2d*.a or libs/FIST in $ACD2D (run 'make lib' there)" >&2
  exit 0
fi
data=${DATA:-${ALPHADECOMP_DATA:-../shared/data}/mpeg7-tracings}
if [ ! -d "$data" ]; then
  echo "acd2d.sh: skipped: $data not found (set DATA or ALPHADECOMP_DATA)" >&2
  exit 0
fi
data=$(cd "$data" && pwd)
runs=${RUNS:-3}
if [ $# -eq 0 ]; then set -- "alphadecomp=build/alphadecomp"; fi
for spec in "$@"; do
  cli=${spec#*=}
  [ -x "$cli" ] || { echo "acd2d.sh: $cli is not an executable (build it first)" >&2; exit 2; }
done

# The driver is ours; it links ACD2D's library and its prebuilt FIST
# triangulator, which is not position-independent.
driver_dir=$(mktemp -d)
trap 'rm -rf "$driver_dir"' EXIT
driver=$driver_dir/acd2d_driver
fist_name=$(basename "$fist" .a)
g++ -O2 -std=c++11 -w -I"$ACD2D/src" -I"$ACD2D/src/mathtool" -I"$ACD2D/src/hull" \
  -I"$ACD2D/src/edge_visibility" -I"$ACD2D/libs/FIST" "$here/acd2d_driver.cpp" "$lib" \
  -L"$ACD2D/libs/FIST" -l"${fist_name#lib}" -no-pie -o "$driver"

specs=()
for spec in "$@"; do specs+=("${spec%%=*}=$(cd "$(dirname "${spec#*=}")" && pwd)/$(basename "${spec#*=}")"); done
"${PYTHON:-/usr/bin/python3}" "$here/interleave.py" "$runs" "$driver" "$data" "${specs[@]}"
