#!/usr/bin/env bash
# Opens the explorer page in headless Chromium: moves the alpha slider and
# checks that the drawn bridges change, moves the tau slider (paper) and the
# min strength slider (natural) and checks that the component count shown is
# the one `alphadecomp decompose` gives at that value, draws a page whose file name holds "<!--<script>", and
# saves a screenshot.
#   explore_browser_test.sh ALPHADECOMP_CLI OUT_DIR
# Exits 77 (skipped) when chromium is not installed.
set -euo pipefail
cli=$1
out=$2
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "explore_browser_test: chromium not found (scripts/install-deps.sh installs it); skipping"
  exit 77
fi
mkdir -p "$out"
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT

fail() { echo "explore_browser_test: FAIL: $*" >&2; exit 1; }

# A comb whose five teeth have different depths, so tau removes its cuts one by one.
shape=$out/comb.wkt
echo "POLYGON((0 0,90 0,90 55,80 55,80 20,70 20,70 35,60 35,60 20,50 20,50 65,40 65,40 20,30 20,30 45,20 45,20 20,10 20,10 80,0 80,0 0))" > "$shape"
page=$out/comb-explore.html
# The tau slider moves the paper's cut rule (the natural preset does not use tau).
"$cli" explore "$shape" --preset paper -o "$page"
[ -s "$page" ] || fail "no page written"

chrome() {
  # No network, no first-run work: the page must work from disk alone.
  "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" "$@" 2>/dev/null
}
dump() { chrome --virtual-time-budget=3000 --dump-dom "file://$page#$1"; }
output() { sed -n "s/.*<output id=\"$1\">\([^<]*\)<\/output>.*/\1/p" | head -n1; }
bridge_lines() { grep -o '<line class="bridge"[^>]*>' || true; }

# alpha: the first and the last sample draw different bridges.
first=$(dump "ai=0")
last=$(dump "ai=1000")
n_first=$(bridge_lines <<<"$first" | wc -l)
n_last=$(bridge_lines <<<"$last" | wc -l)
[ "$n_first" -gt 0 ] || fail "no bridges drawn at the first alpha"
[ "$(output bridge-count <<<"$first")" = "$n_first" ] || fail "bridge count label disagrees with the drawing"
if [ "$(bridge_lines <<<"$first")" = "$(bridge_lines <<<"$last")" ]; then
  fail "moving the alpha slider did not change the drawn bridges"
fi
for a in 0.05 1; do
  expected=$("$cli" bridges "$shape" --alpha "$a" | grep -c '"center"' || true)
  got=$(dump "alpha=$a" | bridge_lines | wc -l)
  [ "$got" = "$expected" ] || fail "alpha=$a: page draws $got bridges, bridges reports $expected"
done
echo "alpha: $n_first bridges at the first sample, $n_last at the last"

# tau: the shown component count is decompose's at the same tau, and it changes.
counts=()
for t in 0.01 0.05 0.1 0.2 0.3 0.6; do
  dom=$(dump "tau=$t")
  shown=$(output component-count <<<"$dom")
  drawn=$(grep -o '<path class="component"' <<<"$dom" | wc -l)
  expected=$("$cli" decompose "$shape" --preset paper --tau "$t" --no-timing | tr -d ' \n' | grep -o '"stats":{[^}]*' | grep -o '"components":[0-9]*' | grep -o '[0-9]*$')
  [ "$shown" = "$expected" ] || fail "tau=$t: page shows $shown components, decompose gives $expected"
  [ "$drawn" = "$expected" ] || fail "tau=$t: page draws $drawn components, decompose gives $expected"
  counts+=("$shown")
  echo "tau=$t: $shown components"
done
[ "$(printf '%s\n' "${counts[@]}" | sort -u | wc -l)" -ge 3 ] || fail "the component count did not change with tau: ${counts[*]}"
[ "${counts[0]}" -gt "${counts[-1]}" ] || fail "raising tau did not lower the component count: ${counts[*]}"

# min strength: under the natural preset the slider runs over part cuts'
# min_strength, and the count shown is decompose's at the same min_strength.
npage=$out/comb-explore-natural.html
"$cli" explore "$shape" --preset natural -o "$npage"
ncounts=()
for s in 0.1 0.3 1 3; do
  dom=$(chrome --virtual-time-budget=3000 --dump-dom "file://$npage#min_strength=$s")
  grep -q '<label for="tau" class="knob-name">min strength</label>' <<<"$dom" || fail "natural: the slider is not labelled min strength"
  shown=$(output component-count <<<"$dom")
  expected=$("$cli" decompose "$shape" --preset natural --min-strength "$s" --no-timing | tr -d ' \n' | grep -o '"stats":{[^}]*' | grep -o '"components":[0-9]*' | grep -o '[0-9]*$')
  [ "$shown" = "$expected" ] || fail "natural min_strength=$s: page shows $shown components, decompose gives $expected"
  ncounts+=("$shown")
  echo "natural min_strength=$s: $shown components"
done
[ "$(printf '%s\n' "${ncounts[@]}" | sort -u | wc -l)" -ge 2 ] || fail "the component count did not change with min strength: ${ncounts[*]}"

# A file name that once kept the page from drawing anything: "<!--<script>"
# in the embedded JSON put the HTML parser into the script's double escaped
# state. Every '<', '>', '&', U+2028 and U+2029 of the JSON is an escape.
hostile="$out/<!--<script>-1 & $(printf '\342\200\250') it's \"quoted\".wkt"
cp "$shape" "$hostile"
hpage=$out/hostile-explore.html
"$cli" explore "$hostile" -o "$hpage"
hdom=$(chrome --virtual-time-budget=3000 --dump-dom "file://$hpage#ai=0")
n_hostile=$(bridge_lines <<<"$hdom" | wc -l)
[ "$n_hostile" = "$n_first" ] || fail "file name <!--<script>: page draws $n_hostile bridges, the plain one $n_first"
grep -q '<h1 id="title">alphadecomp explore: &lt;!--&lt;script&gt;-1 &amp; ' <<<"$hdom" ||
  fail "file name <!--<script>: the page's script did not set the title"
echo "hostile file name: $n_hostile bridges drawn, title set"

chrome --window-size=1400,1100 --virtual-time-budget=3000 --screenshot="$out/explore.png" "file://$page#ai=3&tau=0.05" >/dev/null
[ -s "$out/explore.png" ] || fail "no screenshot"
echo "explore_browser_test: ok; screenshot $out/explore.png"
