#!/usr/bin/env bash
# What a kill -9 of shm_train costs: one run trains uninterrupted; a second, with the same settings,
# is killed by SIGKILL at the given moments and resumed (--resume) after each. For every kill it
# prints how long before it the last checkpoint was written (the training lost), and at the end
# whether the resumed run's policy, evaluations and learning curve (but its wall-clock steps per
# second) are byte-identical to the uninterrupted one's.
#
#   scripts/kill_resume.sh                      # build dir "build"
#   BUILD=build-dev EVERY_S=300 KILLS="200 500 800" STEPS=600000 scripts/kill_resume.sh
#
# EVERY_S is --checkpoint-every-s (shm_train's default is 300 s); the default here is 20 s with
# kills at 25, 55 and 90 s of each invocation, so the measurement takes minutes, not an hour.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${BUILD:-build}"
[[ "$BUILD" = /* ]] || BUILD="$ROOT/$BUILD"
BIN="$BUILD/apps/shm_train"
STEPS="${STEPS:-92160}"
EVERY_S="${EVERY_S:-20}"
KILLS="${KILLS:-25 55 90}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"

if [[ ! -x "$BIN" ]]; then
  echo "kill_resume.sh: $BIN not found; build it first: cmake --build $BUILD -j2 --target shm_train" >&2
  exit 2
fi
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT

common=(--density high --steps "$STEPS" --seed 5 --traffic recorded --traffic-record 600 --eval-every 30720
        --eval-episodes 2 --quiet)
now() { date +%s.%N; }
minus() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", a - b }'; }
below() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }

start=$(now)
"$BIN" "${common[@]}" --checkpoint-every-s "$EVERY_S" --out "$WORK/whole" >/dev/null
echo "uninterrupted: $STEPS steps in $(minus "$(now)" "$start") s"

"$BIN" "${common[@]}" --checkpoint-every-s "$EVERY_S" --out "$WORK/killed" >/dev/null &
pid=$!
for t in $KILLS; do
  began=$(now)
  while kill -0 "$pid" 2>/dev/null && below "$(minus "$(now)" "$began")" "$t"; do sleep 0.2; done
  if ! kill -0 "$pid" 2>/dev/null; then
    echo "the run ended before the kill at $t s; lower STEPS or the kill times" >&2
    exit 2
  fi
  kill -9 "$pid"
  wait "$pid" 2>/dev/null || true
  killed=$(now)
  if [[ -f "$WORK/killed/checkpoint.shmnn" ]]; then
    saved=$(stat -c %.9Y "$WORK/killed/checkpoint.shmnn")
    below "$saved" "$began" && saved=$began  # written by an earlier invocation: this one's start is what was kept
  else
    saved=$began
  fi
  printf 'kill -9 at %3s s of an invocation: %5s s of training lost (since the last checkpoint or the start)\n' \
    "$t" "$(minus "$killed" "$saved")"
  "$BIN" --resume "$WORK/killed" --checkpoint-every-s "$EVERY_S" --quiet >/dev/null &
  pid=$!
done
wait "$pid"

# The learning curve's sps column is wall-clock throughput, which no two runs share: it is left out.
without_sps() { awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "sps") c = i }
                        { out = ""; for (i = 1; i <= NF; ++i) if (i != c) out = out (out == "" ? "" : ",") $i; print out }' "$1"; }
same=yes
for f in policy.shmnn eval.csv; do
  cmp -s "$WORK/whole/$f" "$WORK/killed/$f" || { same=no; echo "differs: $f"; }
done
cmp -s <(without_sps "$WORK/whole/learning_curve.csv") <(without_sps "$WORK/killed/learning_curve.csv") ||
  { same=no; echo "differs: learning_curve.csv (beyond its sps column)"; }
echo "resumed run byte-identical to the uninterrupted one (policy, evaluations, learning curve but its wall-clock sps): $same"
[[ "$same" = yes ]]
