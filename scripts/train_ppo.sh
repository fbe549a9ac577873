#!/usr/bin/env bash
# Trains the shipped PPO policy (models/ppo_bridge.shmnn, the default of `shm_cosim --policy ppo`) on
# the shipped 800 m x 600 m bridge (8 x 6 cells of 100 m) at high traffic density with Canny in the
# loop, and copies its learning curve, evaluations and log into models/ppo_bridge/.
#
#   scripts/train_ppo.sh                 # build dir "build", run dir build/ppo_bridge_run
#   BUILD=build-train scripts/train_ppo.sh
#   RESUME=1 BUILD=build-train scripts/train_ppo.sh   # continue an interrupted run from its checkpoint
#
# Budget: at most 60 minutes on a 2-core machine (the wall time of the shipped run ends train.log:
# ~1 min recording traffic, then 150-370 env steps/s depending on the machine's other load).
#
# Settings, and why they differ from configs/default.yaml (the paper's Table II) where they do:
# - Environment, reward, camera, detector: the defaults (Table I, Sec. IV-C, Canny), density high, so
#   the policy is trained on the setting `shm_cosim --density high` measures. Hidden layers stay 2 x 256:
#   shm_cosim loads the policy with the config's architecture.
# - Traffic "recorded": SUMO runs once (one 300 s warm-up, then 3600 s recorded, ~1 minute) and every
#   episode replays that loop from an offset its seed fixes. SUMO leaves the training loop, and the
#   env stays deterministic per seed, which the trainer's resume and evaluation interleaving rely on.
# - steps 300,000 (98 rollouts of 3072): what fits the budget at ~150-200 env steps/s (the paper
#   trains 5e5 episodes; we can afford a few hundred).
# - configs/ppo_train.yaml: the reward scale, epochs, learning rate, entropy and episode limit, each
#   with its reason.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${BUILD:-build}"
[[ "$BUILD" = /* ]] || BUILD="$ROOT/$BUILD"
RUN="${RUN:-$BUILD/ppo_bridge_run}"
BIN="$BUILD/apps/shm_train"
OUT="$ROOT/models/ppo_bridge"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"

if [[ ! -x "$BIN" ]]; then
  echo "train_ppo.sh: $BIN not found; build it first: cmake -S $ROOT -B $BUILD && cmake --build $BUILD -j2 --target shm_train" >&2
  exit 2
fi
mkdir -p "$OUT"

start=$(date +%s)
if [[ "${RESUME:-0}" = 1 ]]; then
  "$BIN" --resume "$RUN" 2>&1 | tee -a "$OUT/train.log"
else
  rm -rf "$RUN"
  {
    echo "# scripts/train_ppo.sh on $(hostname) at $(date -u +%Y-%m-%dT%H:%M:%SZ), commit $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo '?')"
    echo "# $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
  } > "$OUT/train.log"
  "$BIN" --config "$ROOT/configs/ppo_train.yaml" --net "$ROOT/sumo_scenarios/bridge/bridge.net.xml" \
    --density high --detector canny \
    --steps 300000 --seed 1 --traffic recorded --traffic-record 3600 \
    --checkpoint-every 30720 --eval-every 50000 --eval-episodes 3 \
    --out "$RUN" 2>&1 | tee -a "$OUT/train.log"
fi
end=$(date +%s)
echo "# wall time $((end - start)) s" >> "$OUT/train.log"

cp "$RUN/policy.shmnn" "$ROOT/models/ppo_bridge.shmnn"
cp "$RUN/learning_curve.csv" "$RUN/eval.csv" "$RUN/train_args.txt" "$OUT/"
echo "train_ppo.sh: wrote $ROOT/models/ppo_bridge.shmnn and $OUT/ in $((end - start)) s" >&2
