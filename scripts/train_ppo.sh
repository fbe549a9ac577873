#!/usr/bin/env bash
# Trains the shipped PPO policy (models/ppo_bridge.shmnn, the default of `shm_cosim --policy ppo`) on
# the shipped 800 m x 600 m bridge (8 x 6 cells of 100 m) over a mix of traffic settings with Canny in
# the loop, data-parallel on two MPI ranks, and copies its learning curve, evaluations and log into
# models/ppo_bridge/.
#
#   scripts/train_ppo.sh                 # build dir "build", run dir build/ppo_bridge_run
#   BUILD=build-train scripts/train_ppo.sh
#   RESUME=1 BUILD=build-train scripts/train_ppo.sh   # continue an interrupted run from its checkpoint
#   RANKS=1 scripts/train_ppo.sh         # one process (a build without MPI)
#
# Budget: at most 60 minutes on a 2-core machine (the wall time of the shipped run ends train.log).
#
# Settings, and why they differ from configs/default.yaml (the paper's Table II) where they do:
# - Environment, reward, camera, detector: the defaults (Table I, Sec. IV-C, Canny). Hidden layers stay
#   2 x 256: shm_cosim loads the policy with the config's architecture. Canny only: the CNN costs
#   about 5x more per frame, and the policy sees detections only through the crack channel.
# - Traffic "recorded" over the mix MIX: every density from none to jam, incidents at low and high
#   density, and 2 or 6 vehicles kept on the deck. SUMO runs once per variant (a 300 s warm-up,
#   then 1800 s recorded) and every episode replays one variant from an offset its seed fixes, so
#   SUMO leaves the training loop and the env stays deterministic per seed, which resume and the
#   evaluation interleaving rely on. "+i6" spreads 6 incidents over the 1800 s loop: about one
#   in a survey's time.
# - steps 800,000 (two ranks of 3072 per update): the shipped run took 29 min (415-900 env steps/s
#   with other work on the machine); its evaluations plateau from about 400,000 steps (eval.csv).
# - configs/ppo_train.yaml: the reward scale, epochs, learning rate, entropy and episode limit, each
#   with its reason.
# - Decks of 5 real cracks and no false ones (configs/default.yaml). Decks of 5-10 real and 0-5 false
#   cracks (cracks.count_max, false_count_max) were tried: that policy no longer circled on the deck
#   of make_results.sh that this one circles on (10 real cracks and a false one, seed 1001, episode 7),
#   but flew 1.13-1.15x the lawnmower's time in free flow (low..high, eval_ppo.sh) against 1.02-1.03x.
# - One bridge, Canny alone. BRIDGES (config files for --bridge) and DETECTORS (a --detector list) train
#   over more: a run on both shipped bridges with the CNN in a quarter of the envs
#   (BRIDGES=configs/highway_bridge.yaml DETECTORS=canny,canny,canny,cnn, 2767 s) flew jam in 1.16x the
#   lawnmower's time (this policy 0.81x), high density with 2 incidents in 0.87x (0.86x), free flow in
#   1.00-1.02x, and with the CNN in the loop circled to env.max_steps in 1 of 5 surveys at high density
#   with 2 incidents. The highway bridge has 219 cells to this one's 48, so with half the episodes
#   it had about 4 in 5 of the training steps. Adding high+i12 and jam+i6 to the mix was worse too (jam 1.07x).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${BUILD:-build}"
[[ "$BUILD" = /* ]] || BUILD="$ROOT/$BUILD"
RUN="${RUN:-$BUILD/ppo_bridge_run}"
BIN="$BUILD/apps/shm_train"
OUT="$ROOT/models/ppo_bridge"
RANKS="${RANKS:-2}"
MIX="${MIX:-none,low,medium,high,jam,low+i6,high+i6,c2,c6}"
DETECTORS="${DETECTORS:-canny}"
BRIDGES="${BRIDGES:-}"
STEPS="${STEPS:-800000}"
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
    echo "# scripts/train_ppo.sh on $(hostname) at $(date -u +%Y-%m-%dT%H:%M:%SZ), commit $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo '?')"
    echo "# $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg), $RANKS rank(s), mix $MIX, detectors $DETECTORS, more bridges: ${BRIDGES:-none}"
  } > "$OUT/train.log"
  "${LAUNCH[@]}" "$BIN" --config "$ROOT/configs/ppo_train.yaml" --net "$ROOT/sumo_scenarios/bridge/bridge.net.xml" \
    --mix "$MIX" --detector "$DETECTORS" "${BRIDGE_FLAGS[@]}" \
    --steps "$STEPS" --seed 1 --traffic recorded --traffic-record 1800 \
    --checkpoint-every 61440 --eval-every 100000 --eval-episodes 4 \
    --out "$RUN" 2>&1 | tee -a "$OUT/train.log"
fi
end=$(date +%s)
echo "# wall time $((end - start)) s" >> "$OUT/train.log"

cp "$RUN/policy.shmnn" "$ROOT/models/ppo_bridge.shmnn"
cp "$RUN/learning_curve.csv" "$RUN/eval.csv" "$RUN/train_args.txt" "$OUT/"
echo "train_ppo.sh: wrote $ROOT/models/ppo_bridge.shmnn and $OUT/ in $((end - start)) s" >&2
