#!/usr/bin/env bash
# Measures a PPO policy against the congestion and free-flow targets on the shipped bridge, with
# Canny (unless named) and 5 real cracks, evaluation seeds the training never used, and writes the tables (one
# row per cell, tables.md's layout) to OUT/evaluation.md:
#   1. --density jam, and --density high --incidents 2: lawnmower, greedy and the policy, 5 episodes;
#   2. free flow, densities none..high: lawnmower and the policy, 5 episodes;
#   3. densities none, low, high x 0, 2 or 6 vehicles kept on the deck: the policy, 4 episodes (seed
#      2002), none of which may be truncated at env.max_steps;
#   4. 1's incidents with the CNN in the loop, and the shipped highway bridge
#      (configs/highway_bridge.yaml: densities none and high, 0 or 2 incidents, 3 episodes).
#
#   scripts/eval_ppo.sh [MODEL] [OUT]     # defaults: models/ppo_bridge.shmnn, models/ppo_bridge
# About 10 minutes on 2 cores.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
MODEL="${1:-$ROOT/models/ppo_bridge.shmnn}"
OUT="${2:-$ROOT/models/ppo_bridge}"
BUILD="${BUILD:-$ROOT/build}"
BIN="$BUILD/apps/shm_cosim"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
[[ -x "$BIN" ]] || { echo "eval_ppo.sh: $BIN not found; build first" >&2; exit 2; }
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT

declare -a names=(congestion_jam congestion_incidents free_flow fixed_cars cnn_incidents highway_bridge)
declare -A args=(
  [congestion_jam]="--density jam --policy lawnmower,greedy,ppo --detector canny --episodes 5 --seed 1001"
  [congestion_incidents]="--density high --incidents 2 --policy lawnmower,greedy,ppo --detector canny --episodes 5 --seed 1001"
  [free_flow]="--density none,low,medium,high --policy lawnmower,ppo --detector canny --episodes 5 --seed 1001"
  [fixed_cars]="--density none,low,high --cars 0,2,6 --policy ppo --detector canny --episodes 4 --seed 2002"
  [cnn_incidents]="--density high --incidents 2 --policy lawnmower,greedy,ppo --detector cnn --episodes 5 --seed 1001"
  [highway_bridge]="--config configs/highway_bridge.yaml --density none,high --incidents 0,2 --policy lawnmower,greedy,ppo --detector canny --episodes 3 --seed 1001"
)
cd "$ROOT"  # configs/highway_bridge.yaml names its net relative to the checkout
{
  echo "# PPO policy evaluation"
  echo
  echo "\`scripts/eval_ppo.sh\` with $(basename "$MODEL"), 5 real cracks; per-episode means with 95 % intervals."
} > "$WORK/evaluation.md"
for n in "${names[@]}"; do
  echo "eval_ppo.sh: $n" >&2
  # shellcheck disable=SC2086  # the argument lists split on purpose
  "$BIN" --quiet --model "$MODEL" ${args[$n]} --out "$WORK/$n"
  truncated=$(awk -F, 'NR > 1 && $25 == 1' "$WORK/$n/episodes.csv" | wc -l)
  { echo; echo "## $n"; echo; echo "\`shm_cosim --model $(basename "$MODEL") ${args[$n]}\`; episodes truncated: $truncated"; echo
    cat "$WORK/$n/tables.md"; } >> "$WORK/evaluation.md"
done
mkdir -p "$OUT"
cp "$WORK/evaluation.md" "$OUT/evaluation.md.tmp" && mv "$OUT/evaluation.md.tmp" "$OUT/evaluation.md"
echo "eval_ppo.sh: wrote $OUT/evaluation.md" >&2
