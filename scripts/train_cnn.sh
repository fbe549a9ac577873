#!/usr/bin/env bash
# Trains the shipped CNN crack detector from scratch, the paper's transfer-learning way
# (Sec. III-B-2), and writes models/crack_cnn.shmnn (fine-tuned, used by default),
# models/crack_cnn_pretrained.shmnn (close-ups only) and models/crack_cnn.log (every step's JSON).
#   1. 36,000 synthetic 227 x 227 close-ups in the public crack set's layout, written as two
#      sets of 18,000 (seeds 1 and 3) by two processes at once, one per core;
#   2. pre-training from scratch on both, 25 epochs (cosine learning-rate decay, the eight flips
#      and quarter turns as augmentation), 20 % of each held out. The net's first convolution has
#      16 maps (src/nn/models.hpp): with 8 it stalled at 99.25 % training and 98.9 % held-out
#      accuracy on these same 36,000 close-ups (98.8 % on 24,000), missing hair-line cracks that
#      shrink to a fraction of a pixel in the 64 px input; with 16 it reaches 99.5 % and 99.3 %;
#   Real road photos with crack masks (SHM_CNN_PHOTOS, default ../shared/data/crackforest beside
#   the checkout; skipped when absent) are cut into 128 px patches split by photo: the training
#   photos' patches join steps 2 and 4, the held-out photos' patches are only measured (last line
#   of the log), so the shipped net has seen real texture and is scored on photos it never saw;
#   3. 64 px tiles cut from 1,200 simulator frames with traffic, false cracks, lane markings and
#      carriageway edges, half of the carriageways two-way with a double centre line (seed 2). Until
#      the frames had two-way roads the net had never seen that line, and reported the tiles along
#      it on the shipped bridge's roads (4.6-5.6 false reports per survey with no traffic); in lawnmower
#      surveys (seed 1001) the net fine-tuned on 600 frames found 9.4-9.6 of 10 cracks, on 1,200 9.8-10;
#   4. fine-tuning the whole net on a mix of the simulator tiles, the close-ups and the photo patches
#      (the same 20 % of each held out, so the close-ups held out in step 2 are never trained on),
#      16 epochs. With the convolutions frozen (only the last block and a new head trained) the net
#      kept calling lane lines and carriageway edges cracks: 0.81 held-out accuracy on the tiles,
#      34-44 false reports per survey; training every layer reaches 0.90-0.91 on tiles and halves
#      them. Keeping the close-ups in the mix keeps the close-up accuracy fine-tuning on tiles alone
#      loses;
#   5. concrete, only with SHM_CNN_CONCRETE_STAGE=1 (or SHM_CNN_BASE): fine-tuning the whole net of
#      step 4 for 6 epochs at 5e-4 on the same mix plus 12,000 synthetic concrete patches (seed 5;
#      src/detect/concrete_texture.hpp: aggregate, pores, finishes, formwork, joints, stains,
#      efflorescence, oil, tyre marks, shadows, wet patches, randomised widely) and the training block
#      of the real concrete patches listed four times (SHM_CNN_CONCRETE, default
#      ../shared/data/concrete-metu beside the checkout). The set is split by blocks of file numbers
#      (neighbouring numbers may show one wall): train 1-12000, validation 12001-16000, test
#      16001-20000; the test block is never trained on and never used to choose anything. Off by
#      default because the net it made is not shipped: against the shipped net (step 4), concrete-metu
#      validation 0.751 -> 0.918 and test 0.698 -> 0.938, but CrackForest held-out 0.894 -> 0.876 and
#      close-ups (seed 4242) 0.99225 -> 0.9895, below what the shipped net keeps; the synthetic concrete
#      patches stayed hard for it (0.8365 on seed 4243). Without the synthetic concrete in the mix:
#      validation 0.938, test 0.956, close-ups 0.990, CrackForest 0.876 as well. Its run (SHM_CNN_BASE=the shipped net) took
#      about 40 minutes on 2 cores under a load of 11-16 (the fine-tune itself 1392 s);
#   6. the threshold: detect.cnn.frame_threshold in configs/default.yaml is calibrated on lawnmower surveys
#      with seeds the evaluation never uses (scripts/calibrate_cnn.sh), not here.
# The log ends with the finished net on held-out sets: CrackForest's held-out photos, 4,000 close-ups
# (seed 4242), 2,000 synthetic concrete patches (seed 4243), tiles of 200 fresh frames (seed 4244) and
# the concrete-metu validation and test blocks, each with both classes' precision and recall.
# The whole run from scratch took 1787 s with the photos, with another 2-core job on the machine for
# its first 19 minutes (937 s alone when the fine-tune was 10 epochs on 600 frames' tiles and the
# close-ups weighed twice; it now trains on about 79,000 images for 16 epochs, about 600 s alone);
# models/crack_cnn.log ends with the wall time.
# Usage: scripts/train_cnn.sh [BUILD_DIR]; set SHM_CNN_WORK=DIR to keep the data sets.
# SHM_CNN_PRETRAINED=FILE skips step 2 (and the seed-3 close-ups) and fine-tunes FILE, e.g. the
# shipped models/crack_cnn_pretrained.shmnn: a refresh of the fine-tuned model (the shipped one is
# such a refresh: 1236 s beside two other jobs on the 2 cores; the fine-tune alone is single-threaded).
# SHM_CNN_BASE=FILE skips steps 2 and 4 and runs step 5 from FILE (e.g. the shipped models/crack_cnn.shmnn).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
TOOL="$BUILD/apps/shm_train_cnn"
if [[ -n "${SHM_CNN_WORK:-}" ]]; then
  WORK="$SHM_CNN_WORK"
  mkdir -p "$WORK"
else
  WORK="$(mktemp -d)"
  trap 'rm -rf "$WORK"' EXIT
fi
PHOTOS="${SHM_CNN_PHOTOS:-$ROOT/../shared/data/crackforest}"
CONCRETE="${SHM_CNN_CONCRETE:-$ROOT/../shared/data/concrete-metu}"
mkdir -p "$ROOT/models"
LOG="$ROOT/models/crack_cnn.log"
: > "$LOG"
run() { echo "+ shm_train_cnn $*" | tee -a "$LOG"; "$TOOL" --quiet "$@" | tee -a "$LOG"; }
start=$(date +%s)
if [[ -n "${SHM_CNN_BASE:-}" ]]; then
  cp "$SHM_CNN_BASE" "$WORK/step4.shmnn"
  run --make-dataset "$WORK/closeups" --images 18000 --seed 1
elif [[ -n "${SHM_CNN_PRETRAINED:-}" ]]; then
  cp "$SHM_CNN_PRETRAINED" "$WORK/pretrained.shmnn"
  run --make-dataset "$WORK/closeups" --images 18000 --seed 1
  # Listed three times (the same 20 % held out of each copy) so the close-ups keep what pre-training
  # reached (0.994 on 4,000 close-ups of seed 4242). Held-out close-ups (seed 4242) / frame tiles after
  # the fine-tune: listed once, 10 epochs, 0.987 on the held-out close-ups alone; twice, 10 epochs,
  # 0.989 / 0.927; three times, 10 epochs, 0.9915 / 0.926, with 3.4 false reports per survey at high
  # density; twice, 16 epochs, 0.988 / 0.934; three times, 16 epochs (this), 0.992 / 0.934.
  CLOSEUPS=(--dataset "$WORK/closeups" --dataset "$WORK/closeups" --dataset "$WORK/closeups")
else
  # The two halves of the close-ups are generated in parallel; their logs are appended in order.
  "$TOOL" --quiet --make-dataset "$WORK/closeups_b" --images 18000 --seed 3 > "$WORK/closeups_b.log" &
  gen_b=$!
  run --make-dataset "$WORK/closeups" --images 18000 --seed 1
  wait "$gen_b"
  echo "+ shm_train_cnn --make-dataset $WORK/closeups_b --images 18000 --seed 3" | tee -a "$LOG"
  tee -a "$LOG" < "$WORK/closeups_b.log"
  # Three sets' weight, as in a refresh (above).
  CLOSEUPS=(--dataset "$WORK/closeups" --dataset "$WORK/closeups_b" --dataset "$WORK/closeups")
fi
REAL=() REAL4=()
if [[ -d "$PHOTOS/images" && -d "$PHOTOS/masks" ]]; then
  run --make-patches "$WORK/photos" --photos "$PHOTOS"
  REAL=(--dataset "$WORK/photos/train")
  # About 1,000 patches beside 28,800 close-ups: listed four times in training (the same
  # 20 % held out of each copy) so real texture weighs about an eighth of it.
  REAL4=("${REAL[@]}" "${REAL[@]}" "${REAL[@]}" "${REAL[@]}")
else
  echo "no photos in $PHOTOS: training on synthetic data only" | tee -a "$LOG"
fi
[[ -n "${SHM_CNN_PRETRAINED:-}${SHM_CNN_BASE:-}" ]] ||
  run --dataset "$WORK/closeups" --dataset "$WORK/closeups_b" "${REAL4[@]}" --epochs 25 --seed 1 --out "$WORK/pretrained.shmnn"
STAGE5="${SHM_CNN_CONCRETE_STAGE:-}"
[[ -z "${SHM_CNN_BASE:-}" ]] || STAGE5=1
if [[ -n "$STAGE5" ]]; then
  # The concrete patches of step 5 are generated beside the tiles, one process per core.
  "$TOOL" --quiet --make-concrete "$WORK/concrete" --images 12000 --seed 5 > "$WORK/concrete.log" &
  gen_c=$!
fi
run --make-tiles "$WORK/tiles" --frames 1200 --seed 2
if [[ -n "$STAGE5" ]]; then
  wait "$gen_c"
  echo "+ shm_train_cnn --make-concrete $WORK/concrete --images 12000 --seed 5" | tee -a "$LOG"
  tee -a "$LOG" < "$WORK/concrete.log"
fi
[[ -n "${SHM_CNN_BASE:-}" ]] ||
  run --dataset "$WORK/tiles" "${CLOSEUPS[@]}" "${REAL4[@]}" --init "$WORK/pretrained.shmnn" \
      --epochs 16 --lr 1e-3 --seed 2 --out "$WORK/step4.shmnn"
METU=()
if [[ -d "$CONCRETE/Positive" && -d "$CONCRETE/Negative" ]]; then
  run --make-blocks "$WORK/metu" --numbered "$CONCRETE" --validation-from 12001 --test-from 16001
  METU=(--dataset "$WORK/metu/train" --dataset "$WORK/metu/train" --dataset "$WORK/metu/train" --dataset "$WORK/metu/train")
else
  echo "no concrete photos in $CONCRETE: not measured, and step 5 trains on synthetic concrete only" | tee -a "$LOG"
fi
if [[ -n "$STAGE5" ]]; then
  run --dataset "$WORK/tiles" --dataset "$WORK/closeups" --dataset "$WORK/closeups" "${REAL4[@]}" --dataset "$WORK/concrete" \
      "${METU[@]}" --init "$WORK/step4.shmnn" --epochs 6 --lr 5e-4 --seed 5 --out "$WORK/crack_cnn.shmnn"
else
  cp "$WORK/step4.shmnn" "$WORK/crack_cnn.shmnn"
fi
# Held-out figures of the finished net (the close-up threshold, 0.5, on whole images and tiles).
run --make-dataset "$WORK/closeups_eval" --images 4000 --seed 4242
run --make-concrete "$WORK/concrete_eval" --images 2000 --seed 4243
run --make-tiles "$WORK/tiles_eval" --frames 200 --seed 4244
measure() {
  echo "+ shm_detect --detector cnn --dataset $1" | tee -a "$LOG"
  "$BUILD/apps/shm_detect" --quiet --detector cnn --model "$WORK/crack_cnn.shmnn" --dataset "$1" | tee -a "$LOG"
}
[[ ${#REAL[@]} -eq 0 ]] || measure "$WORK/photos/heldout"
measure "$WORK/closeups_eval"
measure "$WORK/concrete_eval"
measure "$WORK/tiles_eval"
if [[ ${#METU[@]} -gt 0 ]]; then
  measure "$WORK/metu/validation"
  measure "$WORK/metu/test"
fi
[[ -n "${SHM_CNN_BASE:-}" ]] || cp "$WORK/pretrained.shmnn" "$ROOT/models/crack_cnn_pretrained.shmnn"
cp "$WORK/crack_cnn.shmnn" "$ROOT/models/crack_cnn.shmnn"
echo "{\"total_seconds\":$(( $(date +%s) - start ))}" | tee -a "$LOG"
