#!/usr/bin/env bash
# The best method at each time budget per frame, from a `shutter bench` CSV: docs/performance.md's
# table. Per scene and budget: the run with the lowest RMSE among those within the budget, the
# runs within 5% of it, and how much higher the RMSE of the best run is that is neither a
# stratified pattern sampling space and time together (jittered, semi-jittered, n-rooks,
# multi-jittered or a low-discrepancy set, auto among them, as cubes or shaped to motion, not
# padded) nor adaptive.
# Usage: scripts/bench_winners.sh [docs/bench/bench-full.csv]
set -euo pipefail
csv=${1:-docs/bench/bench-full.csv}
stratified='^(jittered|semi-jittered|n-rooks|multi-jittered|hammersley|halton|'
stratified+='larcher-pillichshammer|sobol|auto)$'
awk -F, -v stratified="$stratified" '
  NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  {
    n++
    scene[n] = $col["scene"]; method[n] = $col["method"]; parameter[n] = $col["parameter"]
    rmse[n] = $col["rmse"] + 0
    per_frame[n] = $col["wall_seconds"] / $col["frames"]
    p = $col["pattern"]
    qualifies[n] = $col["integrator"] == "adaptive" || ($col["space_time"] != "padded" && p ~ stratified)
    if (!(scene[n] in seen)) { seen[scene[n]] = 1; scenes[++scene_count] = scene[n] }
  }
  END {
    split("5 10 20 50 100 200", budgets, " ")
    for (s = 1; s <= scene_count; s++) {
      print "== " scenes[s]
      for (b = 1; b <= 6; b++) {
        best = 0; other = 0
        for (i = 1; i <= n; i++) {
          if (scene[i] != scenes[s] || per_frame[i] > budgets[b] / 1000) continue
          if (!best || rmse[i] < rmse[best]) best = i
          if (!qualifies[i] && (!other || rmse[i] < rmse[other])) other = i
        }
        if (!best) { printf "%4d ms: nothing fits\n", budgets[b]; continue }
        ties = ""
        for (i = 1; i <= n; i++) {
          if (i == best || scene[i] != scenes[s] || per_frame[i] > budgets[b] / 1000) continue
          if (rmse[i] <= 1.05 * rmse[best]) ties = ties " " method[i] " " parameter[i]
        }
        printf "%4d ms: %s %s (%.4f)%s", budgets[b], method[best], parameter[best], rmse[best],
               ties == "" ? "" : "; within 5%:" ties
        if (other) {
          printf "; best other: %s %s, x%.2f", method[other], parameter[other],
                 rmse[other] / rmse[best]
        }
        printf "\n"
      }
    }
  }' "$csv"
