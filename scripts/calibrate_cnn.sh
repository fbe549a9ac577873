#!/usr/bin/env bash
# Calibrates the CNN's report threshold on flight frames (detect.cnn.frame_threshold) on what it sees in flight: lawnmower
# surveys of the shipped bridge, 10 real cracks, densities none and high, 0 and 5 false cracks,
# EPISODES episodes each, for every threshold in THRESHOLDS. The seed (SEED, default 3077) is a
# validation seed (src/rl/seeds.hpp; shm_cosim --split validation refuses any other) that the
# evaluations in scripts/make_results.sh (test seeds) never use, so the threshold is chosen on validation
# surveys and not on the surveys it is judged by. Of the thresholds whose false reports per survey stay
# within the budget (<= 1 with no false cracks, <= 2 with 5, at both densities) it picks the one with
# the best F2 score over all these surveys (recall weighted 4x over precision: a missed crack costs an
# inspection more than a false report, which its crop dismisses); when none stays within, the best F2. Recall is not
# monotone in the threshold: a low one merges a crack's tiles with its neighbours' into reports that
# match no crack. Writes the table and the choice to models/crack_cnn_threshold.md; the choice goes
# into configs/default.yaml and config/detect.hpp by hand.
#
#   scripts/calibrate_cnn.sh [BUILD_DIR] [MODEL]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
MODEL="${2:-$ROOT/models/crack_cnn.shmnn}"
SEED="${SEED:-3077}"
EPISODES="${EPISODES:-3}"
THRESHOLDS="${THRESHOLDS:-0.5 0.6 0.7 0.8 0.85 0.9 0.93 0.95 0.97}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
BIN="$BUILD/apps/shm_cosim"
[[ -x "$BIN" ]] || { echo "calibrate_cnn.sh: $BIN not found; build first" >&2; exit 2; }
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT

for t in $THRESHOLDS; do
  printf 'detect:\n  detector: cnn\n  cnn:\n    model: %s\n    frame_threshold: %s\n' "$MODEL" "$t" > "$WORK/t.yaml"
  echo "calibrate_cnn.sh: threshold $t" >&2
  "$BIN" --quiet --config "$WORK/t.yaml" --density none,high --false-cracks 0,5 --cracks 10 --policy lawnmower \
    --detector cnn --episodes "$EPISODES" --split validation --seed "$SEED" --out "$WORK/t$t"
done

/usr/bin/python3 - "$WORK" "$ROOT/models/crack_cnn_threshold.md" "$MODEL" "$SEED" "$EPISODES" $THRESHOLDS <<'PY'
import json, os, sys
work, out, model, seed, episodes, *ts = sys.argv[1:]
budget = {0: 1.0, 5: 2.0}
rows, f2, within = [], {}, {}
for t in ts:
    runs = json.load(open(os.path.join(work, "t" + t, "summary.json")))["runs"]
    within[t] = all(r["false_detections"] <= budget[r["false_cracks"]] for r in runs)
    tp = sum(r["cracks_detected"] for r in runs)
    fn = sum(r["cracks_total"] - r["cracks_detected"] for r in runs)
    fp = sum(r["false_detections"] for r in runs)
    f2[t] = 5 * tp / max(1e-9, 5 * tp + 4 * fn + fp)
    for r in sorted(runs, key=lambda r: (r["density"] != "none", r["false_cracks"])):
        rows.append(f"| {t} | {r['density']} | {r['false_cracks']} | {r['cracks_detected']:.2f} / {r['cracks_total']:.0f} | "
                    f"{r['false_detections']:.2f} | {f2[t]:.3f} | {'yes' if within[t] else 'no'} |")
choice = max(ts, key=lambda t: (within[t], f2[t], -float(t)))
text = [f"# CNN threshold calibration", "",
        f"`scripts/calibrate_cnn.sh` with {os.path.basename(model)}: lawnmower surveys of the shipped bridge, "
        f"10 real cracks, seed {seed}, {episodes} episodes per cell. Per survey: cracks found / real, false reports; "
        "F2: the threshold's score over all its surveys; within budget: <= 1 false report with no false cracks "
        "and <= 2 with 5, at every density.", "",
        "| threshold | density | false cracks | found / real | false reports | F2 | threshold within budget |",
        "|---|---|---|---|---|---|---|", *rows, "",
        f"Chosen: {choice} ({'best F2 within budget' if within[choice] else 'best F2; none within budget'}, {f2[choice]:.3f})", ""]
tmp = out + ".tmp"
with open(tmp, "w") as f:
    f.write("\n".join(text))
os.replace(tmp, out)
print("\n".join(text))
PY
