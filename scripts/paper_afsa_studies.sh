#!/usr/bin/env bash
# The paper's AFSA studies on the clustered tower (section 5.2), run through
# the CLI; writes their data under OUTDIR for the report to plot:
#   figure7/optimize.json, figure7_convergence.csv   Figure 7: 180 fish, 150 generations,
#                                                    4 actuators, with the exhaustive optimum
#   table10/<case>/optimize.json, table10.csv        Table 10: the twelve fish/generation cases
#   table9.csv                                       Table 9: best(first generation) - best(g)
#                                                    at g = 5, 10, ..., 50, per case
#   table11/count_<k>/optimize.json, table11.csv     Table 11: 3..7 actuators (50 fish,
#                                                    100 generations), displacement and control
#                                                    rate at nodes 15, 13, 18
#   seeds/seed_<s>/optimize.json, afsa_seeds.csv     AFSA's gap to the global optimum over seeds
#
# usage: scripts/paper_afsa_studies.sh OUTDIR
# environment: TENSEGRITY (CLI, default build/bin/tensegrity), MODEL (default
#   models/clustered_tower.json), THREADS (default all cores), SEEDS (default 10),
#   TABLE11_NODES (default "15 13 18"), EXHAUSTIVE_ALL=1 to certify counts 5..7 too
#   (C(24, 7) = 346104 closed-loop runs).
set -euo pipefail
if [ $# -ne 1 ]; then
  echo "usage: $0 OUTDIR" >&2
  exit 2
fi
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
OUT="$1"
CLI="${TENSEGRITY:-$ROOT/build/bin/tensegrity}"
MODEL="${MODEL:-$ROOT/models/clustered_tower.json}"
THREADS="${THREADS:-0}"
SEEDS="${SEEDS:-10}"
NODES="${TABLE11_NODES:-15 13 18}"
for tool in jq "$CLI"; do
  command -v "$tool" >/dev/null || { echo "$0: $tool not found" >&2; exit 2; }
done
[ -f "$MODEL" ] || { echo "$0: $MODEL: no such model" >&2; exit 2; }
mkdir -p "$OUT"

opt() { "$CLI" optimize "$MODEL" --threads "$THREADS" "$@"; }

# Writes CSV text to a file atomically.
write_csv() { local f="$1"; cat > "$f.tmp" && mv "$f.tmp" "$f"; }

# ---- Figure 7 --------------------------------------------------------------
opt --count 4 --method afsa --fish 180 --generations 150 --seed 1 --compare --out "$OUT/figure7"
jq -r '"generation,evaluations,best_objective,best_actuators,elapsed_s",
       (.history[] | [.step, .evaluations, .best_objective, (.best_actuators | map(tostring) | join(" ")),
                      .elapsed_s] | @csv)' \
  "$OUT/figure7/optimize.json" | write_csv "$OUT/figure7_convergence.csv"

# ---- Tables 9 and 10 -------------------------------------------------------
cases="I:30:30 II:30:60 III:30:90 IV:30:120 V:30:150 VI:30:180
       VII:60:150 VIII:80:150 IX:100:150 X:120:150 XI:140:150 XII:160:150"
{
  echo "case,fish,total_iterations,convergence_iteration,convergence_time_s,total_time_s,objective,best_actuators,evaluations,cache_hits"
  for c in $cases; do
    IFS=: read -r name fish gens <<< "$c"
    opt --count 4 --method afsa --fish "$fish" --generations "$gens" --seed 1 \
        --out "$OUT/table10/case_$name" >&2
    jq -r --arg case "$name" \
      '[$case, .settings.fish, .settings.generations, .convergence_step,
        .history[.convergence_step].elapsed_s, .wall_time_s, .best_objective,
        (.best_actuators | map(tostring) | join(" ")), .evaluations, .cache_hits] | @csv' \
      "$OUT/table10/case_$name/optimize.json"
  done
} | write_csv "$OUT/table10.csv"
{
  echo "case,iter_5,iter_10,iter_15,iter_20,iter_25,iter_30,iter_35,iter_40,iter_45,iter_50"
  for c in $cases; do
    IFS=: read -r name _ _ <<< "$c"
    # The paper's Table 9: objective at the first iteration minus at iteration g
    # (empty where a run has fewer generations).
    jq -r --arg case "$name" \
      '.history as $h | [$case] + [range(5; 55; 5) as $g
        | if $g < ($h | length) then ($h[1].best_objective - $h[$g].best_objective) else null end]
        | @csv' "$OUT/table10/case_$name/optimize.json"
  done
} | write_csv "$OUT/table9.csv"

# ---- Table 11 ---------------------------------------------------------------
for k in 3 4 5 6 7; do
  extra=()
  if [ "$k" -le 4 ] || [ "${EXHAUSTIVE_ALL:-0}" = 1 ]; then extra=(--compare); fi
  opt --count "$k" --method afsa --fish 50 --generations 100 --seed 1 "${extra[@]}" \
      --out "$OUT/table11/count_$k"
done
{
  echo "actuator_count,actuator_nodes,node,displacement_m,control_rate_pct,objective,global_optimum_objective,global_optimum_nodes"
  for node in $NODES; do
    jq -r --arg n "$node" '[0, "none", ($n | tonumber), .uncontrolled.nodes[$n].max_abs_m, null, null, null, null] | @csv' \
      "$OUT/table11/count_3/optimize.json"
  done
  for k in 3 4 5 6 7; do
    for node in $NODES; do
      jq -r --arg n "$node" \
        '[.actuator_count, (.best_actuators | map(tostring) | join(" ")), ($n | tonumber),
          .best_run.nodes[$n].max_abs_m,
          (if .best_run.nodes[$n].control_rate == null then null else .best_run.nodes[$n].control_rate * 100 end),
          .best_objective, (.global_optimum.objective // null),
          (if .global_optimum then (.global_optimum.actuators | map(tostring) | join(" ")) else null end)] | @csv' \
        "$OUT/table11/count_$k/optimize.json"
    done
  done
} | write_csv "$OUT/table11.csv"

# ---- AFSA against the certified optimum, over seeds ---------------------------
optimum=$(jq '.global_optimum.objective' "$OUT/figure7/optimize.json")
{
  echo "seed,best_objective,best_actuators,global_optimum,gap,relative_gap,found_optimum,convergence_generation,evaluations,wall_time_s"
  for s in $(seq 1 "$SEEDS"); do
    opt --count 4 --method afsa --seed "$s" --out "$OUT/seeds/seed_$s" >&2
    jq -r --argjson opt "$optimum" \
      '[.settings.seed, .best_objective, (.best_actuators | map(tostring) | join(" ")), $opt,
        (.best_objective - $opt), ((.best_objective - $opt) / $opt), (.best_objective == $opt),
        .convergence_step, .evaluations, .wall_time_s] | @csv' "$OUT/seeds/seed_$s/optimize.json"
  done
} | write_csv "$OUT/afsa_seeds.csv"

echo "AFSA studies written under $OUT"
