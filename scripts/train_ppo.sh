#!/usr/bin/env bash
# Trains the shipped PPO policy (models/ppo_bridge.shmnn, the default of `shm_cosim --policy ppo`) on
# the shipped 800 m x 600 m bridge (8 x 6 cells of 100 m) over a mix of recorded traffic, learning
# from the queue-aware rule first, and copies its learning curve, evaluations and log into
# models/ppo_bridge/.
# Seeds (docs/evaluation.md, src/rl/seeds.hpp): it trains on master seed SEED (1) of the training
# range; a change to it is judged on the validation range (shm_cosim --split validation), never on
# scripts/eval_ppo.sh's test seeds, which are for the figures reported once it is chosen.
#
#   scripts/train_ppo.sh                 # build dir "build", run dir build/ppo_bridge_run
#   BUILD=build-train scripts/train_ppo.sh
#   RESUME=1 BUILD=build-train scripts/train_ppo.sh   # continue an interrupted run from its checkpoint
#   RANKS=2 scripts/train_ppo.sh         # data-parallel over two MPI ranks (another run than the shipped one)
#
# Budget: at most 60 minutes on a 2-core machine (the wall time of the shipped run ends train.log).
#
# The recipe: configs/ppo_kickstart.yaml (ppo.teacher .. ppo.kickstart_steps, each with its reason;
# rl/trainer.hpp): behaviour cloning on 12,288 steps of the queue-aware rule's own surveys (40
# epochs, the critic regressed on their returns), then STEPS PPO steps with the kickstarting
# cross-entropy to the rule's action (weight 1 at the start, falling to 0 at 12,288 steps). One
# rank: a run is reproduced exactly from SEED by the same code (the shipped policy by its commit,
# models/ppo_bridge/train.log). docs/evaluation.md ("Learning from the
# rule") has the validation figures it was chosen on and the other training seeds.
#
# Settings, and why they differ from configs/ppo_train.yaml (the plain-PPO recipe of the policy
# before, 800,000 steps over two ranks and both bridges; jam 0.939x the lawnmower over 10 test
# episodes against the rule's 0.668x) where they do:
# - Traffic "recorded" over the mix MIX: free flow, high density, jam, incidents at high density and
#   2 vehicles kept on the deck. SUMO runs once per variant (a 300 s warm-up, then 1800 s recorded)
#   and every episode replays one variant from an offset its seed fixes, so SUMO leaves the training
#   loop and the env stays deterministic per seed, which resume and the evaluation interleaving rely
#   on. "+i6" spreads 6 incidents over the 1800 s loop: about one in a survey's time.
# - Canny only and the shipped bridge only: the rule's action follows from the observation's way to
#   work and the move mask on any grid and with any detector, and the recordings of nine variants
#   on two bridges with the CNN in a quarter of the envs took 10 minutes to set up on a shared
#   machine, the five here 6-7 minutes.
# - Decks of 5 real cracks and no false ones (configs/default.yaml). Hidden layers 2 x 256:
#   shm_cosim loads the policy with the config's architecture.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${BUILD:-build}"
[[ "$BUILD" = /* ]] || BUILD="$ROOT/$BUILD"
RUN="${RUN:-$BUILD/ppo_bridge_run}"
BIN="$BUILD/apps/shm_train"
OUT="$ROOT/models/ppo_bridge"
RANKS="${RANKS:-1}"
MIX="${MIX:-none,high,jam,high+i6,c2}"
DETECTORS="${DETECTORS:-canny}"
BRIDGES="${BRIDGES-}"
STEPS="${STEPS:-3072}"
SEED="${SEED:-1}"
BRIDGE_FLAGS=()
for b in $BRIDGES; do BRIDGE_FLAGS+=(--bridge "$b"); done
LAUNCH=()
[[ "$RANKS" = 1 ]] || LAUNCH=(mpirun -np "$RANKS" --allow-run-as-root --oversubscribe)
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"

if [[ ! -x "$BIN" ]]; then
  echo "train_ppo.sh: $BIN not found; build it first: cmake -S $ROOT -B $BUILD && cmake --build $BUILD -j2 --target shm_train" >&2
  exit 2
fi
mkdir -p "$OUT"
cd "$ROOT"  # a bridge config names its net relative to the checkout

start=$(date +%s)
if [[ "${RESUME:-0}" = 1 ]]; then
  "${LAUNCH[@]}" "$BIN" --resume "$RUN" 2>&1 | tee -a "$OUT/train.log"
else
  rm -rf "$RUN"
  {
    echo "# scripts/train_ppo.sh on $(hostname) at $(date -u +%Y-%m-%dT%H:%M:%SZ), commit $(git -C "$ROOT" describe --always --dirty 2>/dev/null || echo '?')"
    echo "# $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg), $RANKS rank(s), mix $MIX, detectors $DETECTORS, more bridges: ${BRIDGES:-none}"
  } > "$OUT/train.log"
  "${LAUNCH[@]}" "$BIN" --config "$ROOT/configs/ppo_kickstart.yaml" --net "$ROOT/sumo_scenarios/bridge/bridge.net.xml" \
    --mix "$MIX" --detector "$DETECTORS" "${BRIDGE_FLAGS[@]}" \
    --steps "$STEPS" --seed "$SEED" --traffic recorded --traffic-record 1800 \
    --checkpoint-every 61440 --eval-every 100000 --eval-episodes 4 \
    --out "$RUN" 2>&1 | tee -a "$OUT/train.log"
fi
end=$(date +%s)
echo "# wall time $((end - start)) s" >> "$OUT/train.log"

cp "$RUN/policy.shmnn" "$ROOT/models/ppo_bridge.shmnn"
cp "$RUN/learning_curve.csv" "$RUN/eval.csv" "$RUN/train_args.txt" "$OUT/"
echo "train_ppo.sh: wrote $ROOT/models/ppo_bridge.shmnn and $OUT/ in $((end - start)) s" >&2
