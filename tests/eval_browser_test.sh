#!/usr/bin/env bash
# Opens the gallery of `alphadecomp eval --html` in headless Chromium: every
# scored shape is shown once, sorted by RI from the worst up, each with the
# majority vote and both presets drawn; a hostile shape name stays text; the
# page needs nothing but itself. Saves a screenshot.
#   eval_browser_test.sh ALPHADECOMP_CLI FIXTURE_SPLIT OUT_DIR [SHARED_SPLIT]
# With SHARED_SPLIT (the dev split) present, a dozen of its shapes join the
# fixture's. Exits 77 (skipped) when chromium is not installed.
set -euo pipefail
cli=$1
fixture=$2
out=$3
shared=${4:-}
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "eval_browser_test: chromium not found (scripts/install-deps.sh installs it); skipping"
  exit 77
fi
fail() { echo "eval_browser_test: FAIL: $*" >&2; exit 1; }

rm -rf "$out"
mkdir -p "$out"
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
split=$out/split
hostile='<img src=x onerror=alert(1)>&"'"'"'-1'
for sub in Shapes Annotations Majority; do
  mkdir -p "$split/$sub"
  cp "$fixture/$sub"/*.json "$split/$sub/"
  cp "$fixture/$sub/comb-1.json" "$split/$sub/$hostile.json"
  if [ -n "$shared" ] && [ -d "$shared/Shapes" ]; then
    for n in horse-3 octopus-1 spring-15 jar-3 tree-4 watch-13 camel-2 dog-5 crown-10 butterfly-1 hammer-2 lmfish-4; do
      [ -f "$shared/$sub/$n.json" ] && ln -s "$shared/$sub/$n.json" "$split/$sub/$n.json"
    done
  fi
done

page=$out/gallery.html
"$cli" eval --dataset "$split" --preset paper,natural -o "$out/eval.json" --html "$page" --no-timing 2>"$out/eval.log" ||
  fail "eval failed: $(cat "$out/eval.log")"
[ -s "$page" ] || fail "no page written"
if grep -q -e '<script' -e '<link' -e '<img' -e '<iframe' -e ' src="' "$page"; then fail "the page loads something or holds an injected element"; fi
[ "$(grep -o 'https\?://[^"]*' "$page" | sort -u)" = "http://www.w3.org/2000/svg" ] || fail "the page names a URL other than the SVG namespace"

chrome() {
  # No network, no first-run work: the page must work from disk alone.
  "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" "$@" 2>/dev/null
}
dom=$(chrome --virtual-time-budget=3000 --dump-dom "file://$page")
listed=$(sed -n 's/.*"n_shapes_listed": \([0-9]*\).*/\1/p' "$out/eval.json")
shown=$(grep -o '<section class="shape"' <<<"$dom" | wc -l)
# Every shape with usable annotations is shown; the fixture has one with a malformed file.
[ "$shown" -eq $((listed - 1)) ] || fail "the page shows $shown shapes, $((listed - 1)) were scored"
ris=$(grep -o 'data-ri="[^"]*"' <<<"$dom" | sed 's/data-ri="\(.*\)"/\1/')
[ "$ris" = "$(sort -g <<<"$ris")" ] || fail "the shapes are not sorted by RI from the worst up"
figures=$(grep -o '<figure>' <<<"$dom" | wc -l)
[ "$figures" -eq $((3 * shown)) ] || fail "$figures pictures for $shown shapes (majority, paper, natural each)"
grep -q '&lt;img src=x onerror=alert(1)&gt;&amp;"'"'"'-1' <<<"$dom" || fail "the hostile name is not shown as text"
if grep -q '<img' <<<"$dom"; then fail "the hostile name became an element"; fi
grep -q "sorted by natural's RI" <<<"$dom" || fail "the page does not say which RI sorts it"
echo "eval_browser_test: $shown shapes shown, sorted by RI; $(wc -c <"$page") bytes"

chrome --window-size=1300,1400 --virtual-time-budget=3000 --screenshot="$out/gallery.png" "file://$page" >/dev/null
[ -s "$out/gallery.png" ] || fail "no screenshot"
echo "eval_browser_test: ok; screenshot $out/gallery.png"
