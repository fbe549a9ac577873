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
# - Rewards scaled by 0.01 (every Sec. IV-C term, so the optimal policy is the same): with Canny
#   reporting ~9 detections per cell at +10 each, returns are in the thousands and the value loss in
#   the tens of thousands. The global gradient-norm clip (0.5) is shared by actor and critic, so the
#   critic's huge gradient scaled the actor's below Adam's eps: a first run at full scale kept its
#   initial policy (approx_kl ~1e-4, clip fraction 0 over 28 updates). At 0.01 the value loss is ~1
#   and the actor moves (approx_kl ~5e-3, clip fraction ~5 %). SB3 users get the same from
#   VecNormalize's reward scaling. shm_cosim reports the policy under the unscaled rewards.
# - steps 300,000 (98 rollouts of 3072): what fits the budget at ~150-200 env steps/s (the paper
#   trains 5e5 episodes; we can afford a few hundred).
# - epochs 10 instead of 20: with so few rollouts, half the passes halve the update time while the
#   clipped objective and approx_kl (logged) show each update still moving the policy.
# - learning rate 3e-4 (CleanRL / SB3 default) annealed to 0 instead of a fixed 1e-4: 80 updates at
#   1e-4 barely leave the initial policy; annealing keeps the late updates small.
# - entropy coefficient 0.01 instead of 0: keeps the policy exploring the grid in so short a run.
# - env.max_steps 2000 instead of 5000 (training only; truncation is bootstrapped, not terminal, and
#   the observation holds no step counter, so the policy is the same MDP's): more, shorter episodes
#   early on, and greedy evaluations that loop cost at most 2000 steps each.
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
  "$BIN" --net "$ROOT/sumo_scenarios/bridge/bridge.net.xml" --density high --detector canny \
    --steps 300000 --seed 1 --traffic recorded --traffic-record 3600 \
    --set ppo.epochs=10 --set ppo.learning_rate=3e-4 --set ppo.anneal_lr=true --set ppo.entropy_coef=0.01 \
    --set env.max_steps=2000 \
    --set env.reward.move=-0.01 --set env.reward.pause=0 --set env.reward.revisit=-0.01 \
    --set env.reward.crack=0.1 --set env.reward.new_location=0.05 --set env.reward.end=0.2 \
    --checkpoint-every 30720 --eval-every 50000 --eval-episodes 3 \
    --out "$RUN" 2>&1 | tee -a "$OUT/train.log"
fi
end=$(date +%s)
echo "# wall time $((end - start)) s" >> "$OUT/train.log"

cp "$RUN/policy.shmnn" "$ROOT/models/ppo_bridge.shmnn"
cp "$RUN/learning_curve.csv" "$RUN/eval.csv" "$RUN/train_args.txt" "$OUT/"
echo "train_ppo.sh: wrote $ROOT/models/ppo_bridge.shmnn and $OUT/ in $((end - start)) s" >&2
