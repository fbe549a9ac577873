#!/usr/bin/env bash
# Measures a CNN on the real concrete patches of concrete-metu (DIR/Positive, DIR/Negative, 227 px,
# file names numbered in the order they were cut from their photos), split by blocks of file numbers
# as scripts/train_cnn.sh splits it: train 1-12000, validation 12001-16000, test 16001-20000.
#   1. the model as it is, on the validation and the test block;
#   2. the plain fine-tune a user with about 500 labelled patches would run (shm_train_cnn --dataset
#      TRAIN --init MODEL, no other flag) on the patches numbered 1-3300 of the train block (513 of
#      the shared subset), with the validation block as its held-out set, then scored on the test block.
# Prints one JSON line per step. Usage: scripts/eval_concrete.sh [DIR] [MODEL] [BUILD_DIR]; DIR
# defaults to ../shared/data/concrete-metu beside the checkout; set SHM_REAL_WORK=DIR to keep the
# blocks and the fine-tuned model.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
DATA="${1:-$ROOT/../shared/data/concrete-metu}"
MODEL="${2:-$ROOT/models/crack_cnn.shmnn}"
BUILD="${3:-$ROOT/build}"
source "$ROOT/scripts/real_work.sh"
TRAIN="$BUILD/apps/shm_train_cnn" DETECT="$BUILD/apps/shm_detect"
"$TRAIN" --quiet --make-blocks "$WORK/blocks" --numbered "$DATA" --validation-from 12001 --test-from 16001
"$TRAIN" --quiet --make-blocks "$WORK/few" --numbered "$DATA" --validation-from 3301 --test-from 16001
for part in validation test; do
  "$DETECT" --quiet --detector cnn --model "$MODEL" --dataset "$WORK/blocks/$part"
done
"$TRAIN" --quiet --dataset "$WORK/few/train" --init "$MODEL" --out "$WORK/finetuned.shmnn" \
    --heldout "$WORK/blocks/validation" | tail -1
"$DETECT" --quiet --detector cnn --model "$WORK/finetuned.shmnn" --dataset "$WORK/blocks/test"
