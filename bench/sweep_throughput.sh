#!/bin/sh
# Sweep throughput (issue 16: "a sweep case costs at most 1.5x a standalone run --no-plots; two jobs
# give at least 1.9x the throughput of one"). Times, in one session and alternated, ROUNDS rounds of:
#   - CASES standalone `heavesim run --no-plots` of the same scenario, one after the other;
#   - a sweep of CASES cases with --jobs 1;
#   - the same sweep with --jobs 2;
# and prints per round the wall time per case of each and the ratios, then the medians.
# Run on a quiet machine with at least 2 free cores (`uptime` is printed):
#   bench/sweep_throughput.sh [HEAVESIM] [CASES] [ROUNDS]      (defaults: build/app/heavesim 8 3)
set -eu
exe="${1:-build/app/heavesim}"
cases="${2:-8}"
rounds="${3:-3}"
work="$(mktemp -d "${TMPDIR:-/tmp}/sweep_throughput.XXXXXX")"
trap 'rm -rf "$work"' EXIT
# CASES values of the wave amplitude, 1.0 to 1.0 + (CASES - 1) * 0.1 m
values="$(awk -v n="$cases" 'BEGIN { for (k = 0; k < n; ++k) printf "%s%.1f", (k ? "," : ""), 1.0 + 0.1 * k }')"
now() { date +%s.%N; }
uptime
printf 'round,run_s_per_case,sweep_j1_s_per_case,sweep_j2_s_per_case,sweep_j1_over_run,j2_throughput_over_j1\n'
for r in $(seq 1 "$rounds"); do
  t0="$(now)"
  for v in $(echo "$values" | tr , ' '); do
    "$exe" run --no-plots -q --set "waves.amplitude=$v" -o "$work/run_$r" > /dev/null
  done
  t1="$(now)"
  "$exe" sweep -q --no-plots --param "waves.amplitude=$values" --jobs 1 -o "$work/j1_$r" > /dev/null
  t2="$(now)"
  "$exe" sweep -q --no-plots --param "waves.amplitude=$values" --jobs 2 -o "$work/j2_$r" > /dev/null
  t3="$(now)"
  awk -v n="$cases" -v r="$r" -v a="$t0" -v b="$t1" -v c="$t2" -v d="$t3" 'BEGIN {
    run = (b - a) / n; j1 = (c - b) / n; j2 = (d - c) / n
    printf "%d,%.3f,%.3f,%.3f,%.2f,%.2f\n", r, run, j1, j2, j1 / run, j1 / j2 }'
done | tee "$work/rounds.csv"
# medians over the rounds
awk -F, '{ for (c = 2; c <= 6; ++c) v[c, NR] = $c; n = NR }
  END {
    printf "median"
    for (c = 2; c <= 6; ++c) {
      for (i = 1; i <= n; ++i) s[i] = v[c, i]
      for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j) if (s[j] < s[i]) { t = s[i]; s[i] = s[j]; s[j] = t }
      printf ",%s", (n % 2 ? s[(n + 1) / 2] : (s[n / 2] + s[n / 2 + 1]) / 2)
    }
    printf "\n"
  }' "$work/rounds.csv"
uptime
