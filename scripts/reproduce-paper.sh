#!/usr/bin/env bash
# Reproduces the paper's MPEG-7 experiments (Table 1, Figs. 9 and 11-15) from
# ../shared/data/mpeg7 and writes docs/results.md, with galleries under
# out/paper/. Usage: scripts/reproduce-paper.sh [--jobs N]
set -euo pipefail
# A data folder the caller names is relative to the caller, not to the repository.
if [ -n "${ALPHADECOMP_DATA:-}" ]; then ALPHADECOMP_DATA=$(realpath -m -- "$ALPHADECOMP_DATA"); fi
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
if [ "${1:-}" = "--jobs" ]; then jobs=$2; fi
data=${ALPHADECOMP_DATA:-../shared/data}/mpeg7
if [ ! -d "$data" ]; then
  echo "reproduce-paper: $data not found; set ALPHADECOMP_DATA to the shared data folder" >&2
  exit 2
fi

data=$(cd "$data" && pwd)
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs" --target alphadecomp_cli >/dev/null
cli=build/alphadecomp
out=out/paper
rm -rf "$out"
mkdir -p "$out"

classes="octopus dog horse fly beetle"
: >"$out/table1.txt"
for c in $classes; do ls "$data/$c"-*.gif >>"$out/table1.txt"; done
ls "$data"/*-10.gif >"$out/fig9.txt"

# The paper's method and parameters, whatever the default preset is.
for engine in medial convolution; do
  "$cli" batch "@$out/table1.txt" -o "$out/table1-$engine" --jobs "$jobs" --preset paper --engine "$engine"
done
"$cli" batch "@$out/fig9.txt" -o "$out/fig9" --jobs "$jobs" --preset paper
# Fig. 10: ACD (tau 0.05, concavity and cut-length weights 0.5 each, as in
# the paper's caption) against alpha-decomposition on the octopus and dog
# classes, side by side on out/paper/fig10/index.html.
for c in octopus dog; do ls "$data/$c"-*.gif | sort -V; done >"$out/fig10.txt"
"$cli" batch "@$out/fig10.txt" -o "$out/fig10" --jobs "$jobs" --preset paper --tau 0.05 \
  --compare acd --acd-measure sl --acd-weights 0.5,0.5

# Per-class statistics from summary.csv (columns: name,group,input,ok,vertices,
# holes,components,cuts,intolerable,load,sources,bridges_pockets,cuts,total,error).
stats() {
  awk -F, -v classes="$classes" '
    NR > 1 && $4 == 1 { g = $2; n[g]++; v[g] += $5; c[g] += $7; s[g] += $11; b[g] += $12; k[g] += $13; t[g] += $14;
      if (!(g in lo) || $7 < lo[g]) lo[g] = $7; if ($7 > hi[g]) hi[g] = $7 }
    END { split(classes, cl, " "); for (i = 1; i <= 5; i++) { g = cl[i]; if (n[g] == 0) continue;
      printf "%s %d %.2f %d %d %.0f %.3f %.3f %.3f %.3f\n", g, n[g], c[g]/n[g], lo[g], hi[g], v[g]/n[g],
        s[g]/n[g], b[g]/n[g], k[g]/n[g], t[g]/n[g] } }' "$1"
}
median_total() {
  awk -F, 'NR > 1 && $4 == 1 { print $14 }' "$1" | sort -g | awk '{ a[NR] = $1 } END { if (NR) printf "%.3f", (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2 }'
}

stats "$out/table1-medial/summary.csv" >"$out/stats-medial.txt"
stats "$out/table1-convolution/summary.csv" >"$out/stats-convolution.txt"
{
  echo "# Reproducing the paper's MPEG-7 results"
  echo
  echo "Made by \`scripts/reproduce-paper.sh\` on $(date -u +%Y-%m-%d) — $(nproc) cores,"
  echo "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/ {print $2}') GiB."
  echo "\`--preset paper\`: α from 0.05 to 1, τ = 0.05 of D, DP solver. Galleries: \`out/paper/*/index.html\`."
  echo
  echo "## Component counts (Figs. 11–15)"
  echo
  echo "| class | shapes | our mean | our min–max | paper's mean | paper's range | our mean vertices | paper's mean vertices |"
  echo "|---|---|---|---|---|---|---|---|"
  while read -r g n mean lo hi verts _; do
    case $g in
      octopus) pm=9; pr="not given"; pv=1321 ;; dog) pm=8; pr="7–10"; pv=1250 ;;
      horse) pm=8; pr="7–10"; pv=2347 ;; fly) pm=12; pr="9–18"; pv=1662 ;; beetle) pm=8; pr="7–11"; pv=1690 ;;
    esac
    echo "| $g | $n | $mean | $lo–$hi | $pm | $pr | $verts | $pv |"
  done <"$out/stats-medial.txt"
  echo
  echo "## Run times per shape (Table 1)"
  echo
  echo "Means per class in milliseconds; the paper's are in seconds on a 2.53 GHz Core 2 Duo (2012)."
  echo 'The three stage columns start from the polygon, as the paper'"'"'s table does; `total` is `timing_ms.total`, which also counts reading, tracing and normalising the image.'
  echo
  echo "| class | engine | sources | bridges, pockets | cuts | total | paper's total |"
  echo "|---|---|---|---|---|---|---|"
  for engine in medial convolution; do
    while read -r g n mean lo hi verts s b k t; do
      case $g in
        octopus) pt="1.32 s" ;; dog) pt="1.59 s" ;; horse) pt="4.63 s" ;; fly) pt="2.35 s" ;; beetle) pt="2.55 s" ;;
      esac
      echo "| $g | $engine | $s ms | $b ms | $k ms | $t ms | $pt |"
    done <"$out/stats-$engine.txt"
  done
  echo
  echo "Median whole-pipeline time per shape: $(median_total "$out/table1-medial/summary.csv") ms (medial),"
  echo "$(median_total "$out/table1-convolution/summary.csv") ms (convolution)."
  echo
  echo "## The 10th shape of every class (Fig. 9)"
  echo
  echo "$(awk -F, 'NR > 1 && $4 == 1 { n++; c += $7 } END { printf "%d shapes, mean %.2f components", n, c/n }' "$out/fig9/summary.csv");"
  echo "gallery: \`out/paper/fig9/index.html\`."
  echo
  echo "## α-decomposition vs. ACD (Fig. 10)"
  echo
  echo "The octopus and dog classes ($(grep -c . "$out/fig10.txt") shapes), τ = 0.05 of D for both methods; ACD with"
  echo "the SL concavity measure and weights 0.5 (concavity) and 0.5 (cut length), as in the paper's Fig. 10."
  echo "Side by side: \`out/paper/fig10/index.html\`."
  echo
  echo "| class | method | shapes | mean components | min–max | mean time |"
  echo "|---|---|---|---|---|---|"
  for g in octopus dog; do
    for m in alpha acd; do
      awk -F, -v g=$g -v m=$m 'NR > 1 && $4 == 1 && $2 == g { n++; c += $7; t += $14; if (!n0++ || $7 < lo) lo = $7; if ($7 > hi) hi = $7 }
        END { if (n) printf "| %s | %s | %d | %.2f | %d–%d | %.3f ms |\n", g, (m == "acd" ? "ACD" : "α-decomposition"), n, c/n, lo, hi, t/n }' \
        "$out/fig10/$m/summary.csv"
    done
  done
} >"$out/results.md"
# The agreement with people (scripts/eval-human.sh) is another protocol: its
# section is kept as it is.
sed -n '/^## Agreement with people/,$p' docs/results.md >"$out/human.md" 2>/dev/null || true
if [ -s "$out/human.md" ]; then { cat "$out/results.md"; echo; cat "$out/human.md"; } >docs/results.md; else cp "$out/results.md" docs/results.md; fi
echo "reproduce-paper: wrote docs/results.md"
