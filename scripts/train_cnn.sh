#!/usr/bin/env bash
# Trains the shipped CNN crack detector from scratch, the paper's transfer-learning way
# (Sec. III-B-2), and writes models/crack_cnn.shmnn (fine-tuned, used by default),
# models/crack_cnn_pretrained.shmnn (close-ups only) and models/crack_cnn.log (every step's JSON).
#   1. 12,000 synthetic 227 x 227 close-ups in the public crack set's layout (seed 1);
#   2. pre-training from scratch, 10 epochs, 20 % held out;
#   3. 64 px tiles cut from 150 simulator frames with traffic, false cracks and lane markings (seed 2);
#   4. fine-tuning: the pre-trained convolutions frozen under a new head, 8 epochs.
# About 5-10 minutes on the project's 2-core machine. Usage: scripts/train_cnn.sh [BUILD_DIR]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
TOOL="$BUILD/apps/shm_train_cnn"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$ROOT/models"
LOG="$ROOT/models/crack_cnn.log"
: > "$LOG"
run() { echo "+ shm_train_cnn $*" | tee -a "$LOG"; "$TOOL" --quiet "$@" | tee -a "$LOG"; }
start=$(date +%s)
run --make-dataset "$WORK/closeups" --images 12000 --seed 1
run --dataset "$WORK/closeups" --epochs 10 --seed 1 --out "$WORK/pretrained.shmnn"
run --make-tiles "$WORK/tiles" --frames 150 --seed 2
run --dataset "$WORK/tiles" --init "$WORK/pretrained.shmnn" --freeze-conv --epochs 8 --seed 2 --out "$WORK/crack_cnn.shmnn"
cp "$WORK/pretrained.shmnn" "$ROOT/models/crack_cnn_pretrained.shmnn"
cp "$WORK/crack_cnn.shmnn" "$ROOT/models/crack_cnn.shmnn"
echo "{\"total_seconds\":$(( $(date +%s) - start ))}" | tee -a "$LOG"
