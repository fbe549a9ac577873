#!/usr/bin/env bash
# Measures a PPO policy against the congestion and free-flow targets on the shipped bridge, with
# Canny (unless named) and 5 real cracks, on the test seeds (shm_cosim --split test: the range of
# src/rl/seeds.hpp that no choice is made on, docs/evaluation.md), and writes the tables (tables.md's
# layout: one row per cell, then the paired table against the lawnmower, the oracle and the lower
# bound) to OUT/evaluation.md. Every policy of a setting flies the same EPISODES episodes (default 30),
# so each comparison is paired, episode by episode:
#   1. --density jam, and --density high --incidents 2: lawnmower, greedy, queue-aware, the policy and
#      the clairvoyant oracle;
#   2. free flow, densities none..high: lawnmower, queue-aware, the policy and the oracle;
#   3. densities none, low, high x 0, 2 or 6 vehicles kept on the deck: the policy, none of whose
#      episodes may be truncated at env.max_steps;
#   4. 1's incidents with the CNN in the loop, and the shipped highway bridge
#      (configs/highway_bridge.yaml: densities none and high, 0 or 2 incidents), 1's policies.
#
#   scripts/eval_ppo.sh [MODEL] [OUT]     # defaults: models/ppo_bridge.shmnn, models/ppo_bridge
#   EPISODES=30 (per cell; at least 30 for the reported figures), JOBS (sections flown at once,
#   default nproc: each section is one process, as libsumo is one simulation per process),
#   SECTIONS (names of the sections below to fly, default all), WORK (a folder kept after the run: a
#   section whose WORK/NAME/summary.json exists is taken from there, so an interrupted run goes on
#   where it stopped; default a temporary folder, removed)
# About 1.5 hours on 2 cores: a jam episode takes 10 s, the oracle's 40 s, and section 1 alone flies
# 150 of them. A line per finished section shows the progress.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
MODEL="${1:-$ROOT/models/ppo_bridge.shmnn}"
OUT="${2:-$ROOT/models/ppo_bridge}"
BUILD="${BUILD:-$ROOT/build}"
BIN="$BUILD/apps/shm_cosim"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
[[ -x "$BIN" ]] || { echo "eval_ppo.sh: $BIN not found; build first" >&2; exit 2; }
EPISODES="${EPISODES:-30}"
JOBS="${JOBS:-$(nproc)}"
if [[ -n "${WORK:-}" ]]; then
  mkdir -p "$WORK"
else
  WORK="$(mktemp -d)"
  trap 'rm -rf "$WORK"' EXIT
fi

all_sections="congestion_jam congestion_incidents free_flow fixed_cars cnn_incidents highway_bridge"
read -r -a names <<< "${SECTIONS:-$all_sections}"
for n in "${names[@]}"; do
  [[ " $all_sections " = *" $n "* ]] || { echo "eval_ppo.sh: SECTIONS: no section '$n' (sections: $all_sections)" >&2; exit 2; }
done
ALL=lawnmower,greedy,queue-aware,ppo,oracle
TEST="--split test --reference lawnmower --episodes $EPISODES"
declare -A args=(
  [congestion_jam]="--density jam --policy $ALL --detector canny $TEST"
  [congestion_incidents]="--density high --incidents 2 --policy $ALL --detector canny $TEST"
  [free_flow]="--density none,low,medium,high --policy lawnmower,queue-aware,ppo,oracle --detector canny $TEST"
  [fixed_cars]="--density none,low,high --cars 0,2,6 --policy ppo --detector canny --split test --episodes $EPISODES"
  [cnn_incidents]="--density high --incidents 2 --policy $ALL --detector cnn $TEST"
  [highway_bridge]="--config configs/highway_bridge.yaml --density none,high --incidents 0,2 --policy $ALL --detector canny $TEST"
)
cd "$ROOT"  # configs/highway_bridge.yaml names its net relative to the checkout
{
  echo "# PPO policy evaluation"
  echo
  echo "\`scripts/eval_ppo.sh\` with $(basename "$MODEL"), 5 real cracks, $EPISODES test-seed episodes per cell; per-episode"
  echo "means with 95 % intervals, then per cell the paired ratios (time / lawnmower's, / oracle's, / lower bound over"
  echo "the same episodes) with 95 % percentile bootstrap intervals (docs/evaluation.md)."
} > "$WORK/evaluation.md"
start=$(date +%s)
fly() {  # section name: its run into $WORK/NAME, its log beside it
  # shellcheck disable=SC2086  # the argument lists split on purpose
  "$BIN" --quiet --model "$MODEL" ${args[$1]} --out "$WORK/$1" > "$WORK/$1.log" 2>&1
}
declare -A running=()
finish_one() {
  local pid
  wait -n -p pid || { echo "eval_ppo.sh: ${running[$pid]} failed; its log:" >&2; tail -n 20 "$WORK/${running[$pid]}.log" >&2; exit 1; }
  echo "eval_ppo.sh: ${running[$pid]} done, $(( $(date +%s) - start )) s" >&2
  unset "running[$pid]"
}
for n in "${names[@]}"; do
  if [[ -f "$WORK/$n/summary.json" ]]; then echo "eval_ppo.sh: $n taken from $WORK/$n" >&2; continue; fi
  while (( ${#running[@]} >= JOBS )); do finish_one; done
  fly "$n" & running[$!]="$n"
done
while (( ${#running[@]} > 0 )); do finish_one; done
for n in "${names[@]}"; do
  truncated=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "truncated") c = i; next } $c == 1' "$WORK/$n/episodes.csv" | wc -l)
  { echo; echo "## $n"; echo; echo "\`shm_cosim --model $(basename "$MODEL") ${args[$n]}\`; episodes truncated: $truncated"; echo
    cat "$WORK/$n/tables.md"; } >> "$WORK/evaluation.md"
done
mkdir -p "$OUT"
cp "$WORK/evaluation.md" "$OUT/evaluation.md.tmp" && mv "$OUT/evaluation.md.tmp" "$OUT/evaluation.md"
echo "eval_ppo.sh: wrote $OUT/evaluation.md in $(( $(date +%s) - start )) s" >&2
