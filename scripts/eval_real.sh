#!/usr/bin/env bash
# Measures a CNN on real photographs with crack masks (DIR/images/NAME.jpg|png and
# DIR/masks/NAME.png, 255 = crack pixel; e.g. ../shared/data/crackforest, asphalt road photos):
#   1. 128 px patches cut from the photos, split by photo (every 5th photo held out);
#   2. the model as it is, on the held-out patches;
#   3. the default fine-tune (shm_train_cnn --dataset TRAIN --init MODEL, no other flag) on the
#      training photos' patches, scored on the same held-out patches.
# Prints one JSON line per step. Usage: scripts/eval_real.sh DIR [MODEL] [BUILD_DIR]; set
# SHM_REAL_WORK=DIR to keep the patches and the fine-tuned model.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
PHOTOS="${1:?usage: scripts/eval_real.sh DIR [MODEL] [BUILD_DIR]}"
MODEL="${2:-$ROOT/models/crack_cnn.shmnn}"
BUILD="${3:-$ROOT/build}"
source "$ROOT/scripts/real_work.sh"
rm -rf "$WORK/patches"
"$BUILD/apps/shm_train_cnn" --quiet --make-patches "$WORK/patches" --photos "$PHOTOS"
"$BUILD/apps/shm_detect" --quiet --detector cnn --model "$MODEL" --dataset "$WORK/patches/heldout"
"$BUILD/apps/shm_train_cnn" --quiet --dataset "$WORK/patches/train" --init "$MODEL" --out "$WORK/finetuned.shmnn" \
    --heldout "$WORK/patches/heldout" | tail -1
