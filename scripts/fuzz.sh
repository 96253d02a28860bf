#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/*.cpp) with clang and runs each one.
#   scripts/fuzz.sh SECONDS [TARGET...]
# Each target runs SECONDS seconds, seeded from tests/data (its corpus grows in
# $build/corpus/TARGET). Crashes land in $build/artifacts/TARGET/; copy one to
# tests/data/regress/ under a name that says what it found. FUZZ_JOBS=2 runs
# two targets at a time (the default is one). FUZZ_FLAGS adds libFuzzer flags:
# "-fork=1 -ignore_crashes=1" keeps fuzzing past a crash and collects them all.
# Exit code 1 if any target found a crash.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ $# -lt 1 ] || ! [[ "$1" =~ ^[0-9]+$ ]]; then
  echo "usage: scripts/fuzz.sh SECONDS [TARGET...]" >&2
  exit 2
fi
seconds=$1
shift
all_targets=(fuzz_poly fuzz_wkt fuzz_geojson fuzz_shape_json fuzz_image fuzz_pipeline)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all_targets[@]}")
build=${ALPHADECOMP_FUZZ_BUILD_DIR:-build-fuzz}
jobs=${FUZZ_JOBS:-1}

# Fuzzing is optional, so its compiler is not among install-deps.sh's packages.
if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "fuzz: installing clang libclang-rt-14-dev" >&2
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev >/dev/null
fi
bash scripts/install-deps.sh

cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DALPHADECOMP_FUZZ=ON -DALPHADECOMP_TESTS=OFF -DALPHADECOMP_BENCH=OFF >/dev/null
cmake --build "$build" -j2 --target "${targets[@]}"

# The seed files of a target: its formats' fixtures, good and bad, and its regressions.
seeds() {
  local d=tests/data
  case "$1" in
    fuzz_poly) ls $d/*.poly $d/bad/poly_* ;;
    fuzz_wkt) ls $d/*.wkt $d/bad/wkt_* ;;
    fuzz_geojson) ls $d/*.geojson $d/geojson_in.json $d/bad/geojson_* ;;
    fuzz_shape_json) ls $d/shape.json $d/bad/json_* ;;
    fuzz_image) ls $d/images/* ;;
    fuzz_pipeline) ;;
  esac 2>/dev/null || true
  ls $d/regress/"${1#fuzz_}"_* 2>/dev/null || true
}

# Pipeline inputs are byte-coded polygons (see fuzz/fuzz_pipeline.cpp): a few by hand.
pipeline_seeds() {
  local dir=$1
  printf '\x00\x00\x00\x20\x00\x20\x20\x00\x20' >"$dir/seed_square"
  printf '\x00\x00\x00\x30\x00\x30\x30\x18\x30\x18\x10\x10\x10\x10\x30\x00\x30' >"$dir/seed_notch"
  printf '\x01\x00\x00\x40\x00\x40\x40\x00\x40\x10\x10\x10\x20\x20\x20\x20\x10' >"$dir/seed_hole"
  printf '\x05\x00\x00\x40\x00\x40\x40\x00\x40\x10\x10\x10\x20\x20\x20\x20\x10' >"$dir/seed_hole_convolution"
}

run_target() {
  local t=$1
  local corpus=$build/corpus/$t artifacts=$build/artifacts/$t
  mkdir -p "$corpus" "$artifacts"
  for f in $(seeds "$t"); do cp -f "$f" "$corpus/seed_$(basename "$f")"; done
  [ "$t" = fuzz_pipeline ] && pipeline_seeds "$corpus"
  local max_len=4096
  case "$t" in fuzz_image) max_len=16384 ;; fuzz_pipeline) max_len=128 ;; esac
  local status=0 before
  before=$(ls "$artifacts" | wc -l)
  # shellcheck disable=SC2086 # FUZZ_FLAGS is a list of flags
  "$build/$t" "$corpus" -max_total_time="$seconds" -max_len="$max_len" -timeout=20 -rss_limit_mb=2048 \
    -artifact_prefix="$artifacts/" -print_final_stats=1 ${FUZZ_FLAGS:-} >"$build/$t.log" 2>&1 || status=$?
  local found=$(($(ls "$artifacts" | wc -l) - before))
  if [ $status -eq 0 ] && [ $found -gt 0 ]; then status=1; fi
  local runs secs
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/$t.log" | tail -1)
  secs=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$build/$t.log" | tail -1)
  # With -fork, the parent prints no final stats, only its status lines: "#RUNS: ... time: SECSs".
  if [ -z "$runs" ]; then
    local last
    last=$(grep -ao '#[0-9]*: cov: [^#]* time: [0-9]*s' "$build/$t.log" | tail -1 || true)
    if [ -n "$last" ]; then
      runs=$(sed 's/^#\([0-9]*\):.*/\1/' <<<"$last")
      secs=$(sed 's/.* time: \([0-9]*\)s$/\1/' <<<"$last")
    fi
  fi
  local rate=?
  if [ -n "$runs" ] && [ -n "$secs" ] && [ "$secs" -gt 0 ]; then rate=$((runs / secs)); fi
  if [ $status -eq 0 ]; then
    echo "$t: ok, ${runs:-?} runs in ${secs:-?} s (${rate} exec/s), corpus $(ls "$corpus" | wc -l) files"
  else
    echo "$t: FOUND $found CRASH(ES) (exit $status), see $build/$t.log and $artifacts/"
  fi
  return $status
}

failed=0
pids=()
for t in "${targets[@]}"; do
  run_target "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
exit $failed
