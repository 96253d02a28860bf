#!/usr/bin/env bash
# Bit-identical check over the MPEG-7 silhouettes at 14 alpha values: for
# each image and each bridge engine (medial, convolution), the `bridges` JSON
# at every one of the 14 alpha, the `features` JSON and the `decompose` JSON
# (no timings) over all 14 as the samples. A change that is meant to leave
# the output alone (a faster engine, a refactoring) must leave every byte.
#
#   scripts/check-identical.sh [--cli CLI] [--every N] [--jobs N] [--data DIR]
#
# Each image's outputs are hashed into one digest, compared
#   - with $ALPHADECOMP_REFERENCE (another alphadecomp, for example a build of
#     main) run on the same images, when that is set;
#   - else with the digests recorded in tests/data/identical/mpeg7_14_alpha.txt
#     (all 1400 images), which ALPHADECOMP_UPDATE_GOLDEN=1 rewrites for the
#     images checked.
# --every N checks every N-th image only (sorted by name, so always the same
# images); ctest takes N from ALPHADECOMP_IDENTICAL_EVERY (10, or 50 in a
# sanitized build). Without --every all 1400 are checked.
# The images are $ALPHADECOMP_DATA/mpeg7 (else DIR/mpeg7, else ../shared/data/mpeg7);
# without them the script says so and exits 77 (skipped).
# Exit 0: all the same; 1: differences (the images are listed); 2: usage.
set -euo pipefail
export LC_ALL=C
root=$(cd "$(dirname "$0")/.." && pwd)
cli=$root/build/alphadecomp
every=1
jobs=2
data_dir=$root/../shared/data
while [ $# -gt 0 ]; do
  case $1 in
    --cli) cli=$2; shift 2 ;;
    --every) every=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --data) data_dir=$2; shift 2 ;;
    *) echo "check-identical: unknown argument $1" >&2; exit 2 ;;
  esac
done
recorded=$root/tests/data/identical/mpeg7_14_alpha.txt
data=${ALPHADECOMP_DATA:-$data_dir}/mpeg7
if [ ! -d "$data" ]; then
  echo "check-identical: $data not found (set ALPHADECOMP_DATA); skipping"
  exit 77
fi
cli=$(realpath "$cli")
[ -x "$cli" ] || { echo "check-identical: $cli is not a program" >&2; exit 2; }

# The paper's 8 geometric samples in [0.05, 1], then 6 more below, between
# and on them. Given in this order, so that an engine that keeps state from
# one alpha to the next within a run sees alpha rise, fall and repeat.
alphas="0.05 0.07670637023171956 0.11767734468251262 0.18053203938204976 0.2769591490305376"
alphas+=" 0.42489062049196813 0.6518363448688392 1 0.01 0.02 0.1 0.2 0.5 1"
alpha_list=$(echo "$alphas" | tr ' ' ',')

# One image's digest: every output and exit code in a fixed order. Run in the
# data folder with the bare file name, so that the "input" fields (and so the
# digests) do not depend on where the data lives.
digest() {  # cli, image name
  local bin=$1 name=$2 e a
  {
    for e in medial convolution; do
      for a in $alphas; do
        echo "bridges $e $a"
        "$bin" bridges "$name" --alpha "$a" --engine "$e" || echo "exit $?"
      done
      echo "features $e"
      "$bin" features "$name" --alphas "$alpha_list" --engine "$e" || echo "exit $?"
      echo "decompose $e"
      "$bin" decompose "$name" --alphas "$alpha_list" --engine "$e" --no-timing || echo "exit $?"
    done
  } 2>&1 | sha256sum | cut -c1-16
}
export -f digest
export alphas alpha_list

# All digests of one CLI, "name digest" a line, sorted by name.
digests() {  # cli, output file
  (cd "$data" && printf '%s\n' "${images[@]}" |
    xargs -P "$jobs" -I{} bash -c 'echo "{} $(digest "$0" "{}")"' "$1") | LC_ALL=C sort >"$2"
}

mapfile -t all < <(cd "$data" && ls -- *.gif | LC_ALL=C sort)
images=()
for i in "${!all[@]}"; do
  if [ $((i % every)) -eq 0 ]; then images+=("${all[$i]}"); fi
done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "check-identical: ${#images[@]} of ${#all[@]} images x 14 alpha x 2 engines; $cli"
digests "$cli" "$out/ours.txt"

if [ -n "${ALPHADECOMP_REFERENCE:-}" ]; then
  echo "check-identical: against the reference $ALPHADECOMP_REFERENCE"
  digests "$(realpath "$ALPHADECOMP_REFERENCE")" "$out/expected.txt"
elif [ "${ALPHADECOMP_UPDATE_GOLDEN:-}" = 1 ]; then
  mkdir -p "$(dirname "$recorded")"
  # The images not checked this time keep their recorded digests.
  { [ -f "$recorded" ] && join -v1 "$recorded" "$out/ours.txt"; cat "$out/ours.txt"; } | LC_ALL=C sort >"$out/new.txt"
  cp "$out/new.txt" "$recorded"
  echo "check-identical: recorded $(wc -l <"$out/ours.txt") digests in ${recorded#"$root"/}"
  exit 0
else
  [ -f "$recorded" ] || { echo "check-identical: no ${recorded#"$root"/}; record it with ALPHADECOMP_UPDATE_GOLDEN=1" >&2; exit 1; }
  join "$recorded" "$out/ours.txt" -o 1.1,1.2 >"$out/expected.txt"
  if [ "$(wc -l <"$out/expected.txt")" -ne "${#images[@]}" ]; then
    echo "check-identical: images without a recorded digest:"
    join -v2 "$recorded" "$out/ours.txt" | head -20
    exit 1
  fi
fi

if cmp -s "$out/expected.txt" "$out/ours.txt"; then
  echo "check-identical: all ${#images[@]} images bit-identical"
  exit 0
fi
echo "check-identical: images whose outputs differ (name, expected digest, ours):"
join "$out/expected.txt" "$out/ours.txt" | awk '$2 != $3' | head -50
exit 1
