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
#   3. 64 px tiles cut from 150 simulator frames with traffic, false cracks and lane markings (seed 2);
#   4. fine-tuning on a mix of the simulator tiles and the seed-1 close-ups (the same 20 % of each
#      held out, so the close-ups held out in step 2 are never trained on): the first five
#      convolution blocks frozen, the last one and a new head trained, 10 epochs. Training on the
#      mix keeps the close-up accuracy that fine-tuning on tiles alone loses; mixing in both
#      close-up sets instead tipped the net towards close-ups and it lost its edge over Canny on
#      rendered frames (tests/detect/test_cnn.cpp).
# About 15-25 minutes on the project's 2-core machine under load (models/crack_cnn.log ends with
# the wall time). Usage: scripts/train_cnn.sh [BUILD_DIR]; set SHM_CNN_WORK=DIR to keep the data sets.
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
mkdir -p "$ROOT/models"
LOG="$ROOT/models/crack_cnn.log"
: > "$LOG"
run() { echo "+ shm_train_cnn $*" | tee -a "$LOG"; "$TOOL" --quiet "$@" | tee -a "$LOG"; }
start=$(date +%s)
# The two halves of the close-ups are generated in parallel; their logs are appended in order.
"$TOOL" --quiet --make-dataset "$WORK/closeups_b" --images 18000 --seed 3 > "$WORK/closeups_b.log" &
gen_b=$!
run --make-dataset "$WORK/closeups" --images 18000 --seed 1
wait "$gen_b"
echo "+ shm_train_cnn --make-dataset $WORK/closeups_b --images 18000 --seed 3" | tee -a "$LOG"
tee -a "$LOG" < "$WORK/closeups_b.log"
run --dataset "$WORK/closeups" --dataset "$WORK/closeups_b" --epochs 25 --seed 1 --out "$WORK/pretrained.shmnn"
run --make-tiles "$WORK/tiles" --frames 150 --seed 2
run --dataset "$WORK/tiles" --dataset "$WORK/closeups" --init "$WORK/pretrained.shmnn" \
    --freeze-conv --train-last-conv --epochs 10 --lr 1e-3 --seed 2 --out "$WORK/crack_cnn.shmnn"
cp "$WORK/pretrained.shmnn" "$ROOT/models/crack_cnn_pretrained.shmnn"
cp "$WORK/crack_cnn.shmnn" "$ROOT/models/crack_cnn.shmnn"
echo "{\"total_seconds\":$(( $(date +%s) - start ))}" | tee -a "$LOG"
