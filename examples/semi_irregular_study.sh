#!/usr/bin/env bash
# The drilling semi in irregular seas (issue 14, item 5; README, "The drilling semi in irregular seas"):
# the rig on examples/rig_semi.yaml in long-crested JONSWAP head seas (gamma 3.3), Hs 4, 6, 8 m x Tp 10, 12,
# 14 s, SEEDS seeds per sea state, 900 s runs (analysis window 120 .. 900 s), seal friction and the AHC on.
# Writes, besides the sweep's own files (OUT/sweep.csv, OUT/sweep_summary.csv, OUT/cases/):
#   OUT/semi_irregular_study.csv   per sea state over the seeds: mean and 90th percentile of the significant
#                                  (4 std) crown-block and platform heave (m), mean and 10th percentile (the
#                                  worse end) of the efficiency 1 - std(crown) / std(platform), end-stop hits
#   OUT/semi_irregular_study.png   the significant crown-block heave and the efficiency against Tp, per Hs
# and prints the table (markdown) and the wall time.
#   examples/semi_irregular_study.sh OUT [SEEDS (20)] [JOBS (2)]
# HEAVESIM=path selects the binary (default: build/app/heavesim). Rerunning resumes (finished cases are
# skipped; the printed wall time is then that of the rest).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
heavesim="${HEAVESIM:-$here/build/app/heavesim}"
out="${1:?usage: examples/semi_irregular_study.sh OUT [SEEDS] [JOBS]}"
seeds="${2:-20}"
jobs="${3:-2}"
mkdir -p "$out"
start=$(date +%s)
"$heavesim" sweep "$here/examples/rig_semi.yaml" --param waves.hs=4,6,8 --param waves.tp=10,12,14 \
  --param "waves.seed=1:$seeds:1" --set waves.type=irregular --set simulation.duration=900 \
  --set ahc.enabled=true --set friction.enabled=true --no-plots --quiet --out "$out" --jobs "$jobs"
wall=$(($(date +%s) - start))

# the study's columns of the seed summary, by name
awk -F, -v OFS=, '
  NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i
            n = split("waves.hs waves.tp cases cases_not_ok mean_crown_block_heave_significant_m p90_crown_block_heave_significant_m mean_platform_heave_significant_m p90_platform_heave_significant_m mean_efficiency p10_efficiency mean_end_stop_hits p90_end_stop_hits", want, " ")
            for (k = 1; k <= n; ++k) if (!(want[k] in c)) { print "no column " want[k] " in sweep_summary.csv" > "/dev/stderr"; exit 1 }
            print "hs_m,tp_s,cases,cases_not_ok,mean_crown_block_heave_significant_m,p90_crown_block_heave_significant_m,mean_platform_heave_significant_m,p90_platform_heave_significant_m,mean_efficiency,p10_efficiency,mean_end_stop_hits,p90_end_stop_hits"
            next }
  { line = ""; for (k = 1; k <= n; ++k) line = line (k > 1 ? OFS : "") $(c[want[k]]); print line }
' "$out/sweep_summary.csv" > "$out/semi_irregular_study.csv.tmp"
mv "$out/semi_irregular_study.csv.tmp" "$out/semi_irregular_study.csv"  # no half-written table

echo "| Hs (m) | Tp (s) | cases (not ok) | crown-block heave, significant: mean / p90 (m) | platform heave, significant: mean / p90 (m) | efficiency: mean / p10 | end-stop hits: mean / p90 |"
echo "| ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
awk -F, 'NR > 1 { printf "| %g | %g | %d (%d) | %.4f / %.4f | %.3f / %.3f | %.1f %% / %.1f %% | %g / %g |\n",
                  $1, $2, $3, $4, $5, $6, $7, $8, 100 * $9, 100 * $10, $11, $12 }' "$out/semi_irregular_study.csv"
echo "wall time: ${wall} s for $((9 * seeds)) cases with --jobs $jobs (load: $(cut -d' ' -f1-3 /proc/loadavg))"

if command -v gnuplot > /dev/null 2>&1; then
  gnuplot <<EOF
set datafile separator ','
set terminal pngcairo size 1200,500
set output '$out/semi_irregular_study.png'
set multiplot layout 1,2 title 'Drilling semi (examples/rig_semi.yaml), JONSWAP head seas, AHC and friction on: $seeds seeds per sea state' noenhanced
set grid
set key top left
set xlabel 'Tp (s)'
set xrange [9.5:14.5]
set ylabel 'significant crown-block heave (m)'
plot for [h in "4 6 8"] '$out/semi_irregular_study.csv' using (\$1 == h ? \$2 : NaN):5 with linespoints lw 2 lc (h / 2) title 'Hs '.h.' m, mean', \
     for [h in "4 6 8"] '' using (\$1 == h ? \$2 : NaN):6 with linespoints dt 2 lc (h / 2) title 'Hs '.h.' m, p90'
set ylabel 'efficiency 1 - std(crown)/std(platform) (%)'
set key bottom right
plot for [h in "4 6 8"] '$out/semi_irregular_study.csv' using (\$1 == h ? \$2 : NaN):(100 * \$9) with linespoints lw 2 lc (h / 2) title 'Hs '.h.' m, mean', \
     for [h in "4 6 8"] '' using (\$1 == h ? \$2 : NaN):(100 * \$10) with linespoints dt 2 lc (h / 2) title 'Hs '.h.' m, p10'
unset multiplot
EOF
  echo "wrote $out/semi_irregular_study.csv and $out/semi_irregular_study.png"
else
  echo "wrote $out/semi_irregular_study.csv (gnuplot not found: no plot; Debian package gnuplot-nox)"
fi
