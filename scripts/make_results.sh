#!/usr/bin/env bash
# Regenerates results/: the paper's Table III (detectors), Tables IV and V (false cracks x cars, Canny
# and CNN), the same tables over traffic density, the figures (reward convergence, detection and time
# per scheme, time/pauses/skips against density, PPO against the lawnmower plan), one episode video,
# a crack map, results/README.md and the headline table of README.md. Independent runs go to parallel processes (libsumo is one
# simulation per process); a line per finished run shows the progress and the ETA.
#
#   scripts/make_results.sh                # the full suite, about 30-60 minutes on 2 cores
#   QUICK=1 OUT=/tmp/r scripts/make_results.sh   # 1 episode per cell, short training: checks the pipeline
#   LIST=1 scripts/make_results.sh                # prints the runs it would start, and stops
#
# Knobs (environment): BUILD (build dir, default build), OUT (default results), JOBS (parallel
# processes, default nproc), EPISODES (per PPO/lawnmower cell, default 10), RANDOM_EPISODES (per
# random cell, default 3: random episodes are ~10x longer), TRAIN_STEPS (per reward-convergence run,
# default 30720 = 10 rollouts of 3072), HELDOUT_IMAGES (Table III close-ups, default 1000),
# CONGESTION_EPISODES (per congestion cell, default 5, as the congestion targets are stated; jam
# episodes are ~5x longer), EVAL_SEED
# (master seed of every evaluation episode, default 10000, the first test seed of src/rl/seeds.hpp),
# TRAIN_SEED (default 11; the shipped policy was trained with seed 1).
# Evaluation runs on test seeds, which no training run and no choice has seen (docs/evaluation.md).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${BUILD:-build}"
[[ "$BUILD" = /* ]] || BUILD="$ROOT/$BUILD"
OUT="${OUT:-$ROOT/results}"
JOBS="${JOBS:-$(nproc)}"
EPISODES="${EPISODES:-10}"
RANDOM_EPISODES="${RANDOM_EPISODES:-3}"
TRAIN_STEPS="${TRAIN_STEPS:-30720}"
EVAL_SEED="${EVAL_SEED:-10000}"
TRAIN_SEED="${TRAIN_SEED:-11}"
HELDOUT_IMAGES="${HELDOUT_IMAGES:-1000}"
CONGESTION_EPISODES="${CONGESTION_EPISODES:-5}"
PY=/usr/bin/python3  # Debian's interpreter, the one with matplotlib
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"

for tool in shm_cosim shm_train shm_detect shm_train_cnn shm_bench shm_report; do
  if [[ ! -x "$BUILD/apps/$tool" ]]; then
    echo "make_results.sh: $BUILD/apps/$tool not found; build first: bash scripts/install.sh" >&2
    exit 2
  fi
done
"$PY" -c "import matplotlib" 2>/dev/null || { echo "make_results.sh: $PY lacks matplotlib (apt-get install python3-matplotlib)" >&2; exit 2; }

WORK="$(mktemp -d "${TMPDIR:-/tmp}/shm_results.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$WORK/runs" "$WORK/logs"
COSIM_FLAGS="" TRAIN_FLAGS=""
if [[ "${QUICK:-0}" = 1 ]]; then
  # One episode a cell, cut at 60 steps, and one rollout of training: checks the pipeline, not the figures.
  EPISODES=1 RANDOM_EPISODES=1 TRAIN_STEPS=3072 HELDOUT_IMAGES=40 CONGESTION_EPISODES=1
  printf 'env:\n  max_steps: 60\n' > "$WORK/quick.yaml"
  COSIM_FLAGS="--config $WORK/quick.yaml" TRAIN_FLAGS="--set env.max_steps=60"
fi

# One job a line: NAME<TAB>WEIGHT<TAB>COMMAND. WEIGHT is a rough cost in seconds, for the ETA and for
# starting the longest jobs first.
COSIM="$BUILD/apps/shm_cosim --quiet --seed $EVAL_SEED $COSIM_FLAGS"
jobs_file="$WORK/jobs.tsv"
: > "$jobs_file"
job() { printf '%s\t%s\t%s\n' "$1" "$2" "$3" >> "$jobs_file"; }

# Table III: held-out close-ups (a seed never trained on) and per-frame timing.
job detectors 240 "$BUILD/apps/shm_train_cnn --quiet --make-dataset $WORK/heldout --images $HELDOUT_IMAGES --seed 90001 >/dev/null \
  && for d in canny cnn; do $BUILD/apps/shm_detect --detector \$d --dataset $WORK/heldout; done > $WORK/runs/detectors.jsonl \
  && $BUILD/apps/shm_bench --only detect_canny > $WORK/runs/bench_detect.jsonl \
  && $BUILD/apps/shm_bench --only detect_cnn >> $WORK/runs/bench_detect.jsonl"

for det in canny cnn; do
  # Tables IV / V: 10 real cracks, false cracks {0,1,2,5} x cars {0,2}, the trained policy.
  for cars in 0 2; do
    job "cars_${det}_ppo_cars${cars}" $((EPISODES * 20)) \
      "$COSIM --policy ppo --detector $det --cracks 10 --false-cracks 0,1,2,5 --cars $cars --episodes $EPISODES --out $WORK/runs/cars_${det}_ppo_cars${cars}"
  done
  # Random baselines for the tables and the convergence figures (5 and 10 cracks).
  job "cars_${det}_random" $((RANDOM_EPISODES * 160)) \
    "$COSIM --policy random --detector $det --cracks 5,10 --false-cracks 0 --cars 0,2 --episodes $RANDOM_EPISODES --out $WORK/runs/cars_${det}_random"
  # Density tables: live SUMO flows instead of the fixed cars.
  for dens in none low medium high; do
    job "density_${det}_ppo_${dens}" $((EPISODES * 40)) \
      "$COSIM --policy ppo --detector $det --cracks 10 --false-cracks 0,1,2,5 --density $dens --episodes $EPISODES --out $WORK/runs/density_${det}_ppo_${dens}"
    job "density_${det}_random_${dens}" $((RANDOM_EPISODES * 60)) \
      "$COSIM --policy random --detector $det --cracks 10 --false-cracks 0 --density $dens --episodes $RANDOM_EPISODES --out $WORK/runs/density_${det}_random_${dens}"
  done
  job "density_${det}_lawnmower" $((EPISODES * 16)) \
    "$COSIM --policy lawnmower --detector $det --cracks 10 --false-cracks 0 --density none,low,medium,high --episodes $EPISODES --out $WORK/runs/density_${det}_lawnmower"
  # Reward convergence (the paper's Figs. 5-8): 5 and 10 cracks, with and without 2 cars.
  for cracks in 5 10; do
    for cars in 0 2; do
      name="train_${det}_cracks${cracks}_cars${cars}"
      w=$((TRAIN_STEPS / 100)); [[ $det = cnn ]] && w=$((TRAIN_STEPS / 40))
      job "$name" "$w" "$BUILD/apps/shm_train --config $ROOT/configs/ppo_train.yaml --detector $det --cracks $cracks --cars $cars \
        --steps $TRAIN_STEPS --seed $TRAIN_SEED --eval-episodes 0 $TRAIN_FLAGS --out $WORK/runs/$name"
    done
  done
done
# Congestion (standing queues and incidents, Alg. 1's skips): the rules, the shipped policy and the
# clairvoyant oracle (about four times a rule's cost).
for dens in high jam; do
  job "congestion_${dens}" $((CONGESTION_EPISODES * 16 * 40)) \
    "$COSIM --policy lawnmower,greedy,queue-aware,ppo,oracle --detector canny --density $dens --incidents 0,2 --episodes $CONGESTION_EPISODES --out $WORK/runs/congestion_${dens}"
done
job video 60 "mkdir -p $WORK/runs/video && $COSIM --policy ppo --detector canny --cracks 10 --density high --episodes 1 --record $WORK/runs/video/episode.mp4 --out $WORK/runs/video"

# Runs the jobs, longest first, JOBS at a time; each job's output goes to its log. The list goes to
# the report too, which prints every command; LIST=1 prints it and stops.
sort -t$'\t' -k2,2nr "$jobs_file" -o "$jobs_file"
cp "$jobs_file" "$WORK/runs/jobs.tsv"
if [[ "${LIST:-0}" = 1 ]]; then cut -f1,3 "$jobs_file" | sed "s|$WORK|\$WORK|g"; exit 0; fi
total_jobs=$(wc -l < "$jobs_file")
total_weight=$(awk -F'\t' '{s += $2} END {print s}' "$jobs_file")
echo "make_results.sh: $total_jobs runs on $JOBS processes, episodes $EPISODES (random $RANDOM_EPISODES), training $TRAIN_STEPS steps; work in $WORK" >&2
start=$(date +%s)
declare -A running_name=() running_weight=()
done_jobs=0 done_weight=0 failed=0
finish_one() {
  local pid
  wait -n -p pid || { echo "make_results.sh: ${running_name[$pid]} failed; its log:" >&2; tail -n 20 "$WORK/logs/${running_name[$pid]}.log" >&2; failed=1; }
  done_jobs=$((done_jobs + 1)) done_weight=$((done_weight + running_weight[$pid]))
  local el=$(( $(date +%s) - start ))
  local eta=$(( el * (total_weight - done_weight) / (done_weight > 0 ? done_weight : 1) ))
  printf 'make_results.sh: [%d/%d] %-32s elapsed %dm%02ds  eta %dm%02ds\n' "$done_jobs" "$total_jobs" "${running_name[$pid]}" \
    $((el / 60)) $((el % 60)) $((eta / 60)) $((eta % 60)) >&2
  unset "running_name[$pid]" "running_weight[$pid]"
}
while IFS=$'\t' read -r name weight cmd; do
  while (( ${#running_name[@]} >= JOBS )); do finish_one; done
  (( failed == 0 )) || break
  bash -c "$cmd" > "$WORK/logs/$name.log" 2>&1 &
  running_name[$!]="$name" running_weight[$!]="$weight"
done < "$jobs_file"
while (( ${#running_name[@]} > 0 )); do finish_one; done
(( failed == 0 )) || { echo "make_results.sh: stopped; $OUT is unchanged" >&2; exit 1; }

# Tables and claims (shm_report, from the sweeps' summaries), then figures and README around them
# into a staging folder, moved into $OUT file by file. The video's run repeats a table cell and the
# congestion sweeps have a table of their own, so neither is among the table cells.
# shm_report reads the sweeps' config for the facts it states (flows, incidents, the deck's grid).
"$BUILD/apps/shm_report" --cells "$WORK"/runs/cars_* "$WORK"/runs/density_* --congestion "$WORK"/runs/congestion_* \
  --detectors "$WORK/runs/detectors.jsonl" --bench "$WORK/runs/bench_detect.jsonl" $COSIM_FLAGS --out "$WORK/report"
stage="$WORK/stage"
mkdir -p "$stage/tables" "$stage/data/learning_curves"
# data/: every episode (the video's run repeats a table cell), every run's summary, the learning curves, Table III's
# figures, shm_report's report and claims; the commands for the README, with $WORK for the scratch folder.
cp "$WORK"/report/tables/*.md "$stage/tables/"
# Columns by name: a run without close-ups has no closeups / closeup_time_s (left empty there).
printf '%s\n' "$WORK"/runs/*/episodes.csv | grep -v '/video/' | LC_ALL=C sort | xargs "$PY" -c '
import csv, sys
rows = [r for p in sys.argv[1:] for r in csv.DictReader(open(p))]
header = list(dict.fromkeys(k for p in sys.argv[1:] for k in csv.DictReader(open(p)).fieldnames))
w = csv.DictWriter(sys.stdout, fieldnames=header, restval="", lineterminator="\n")
w.writeheader()
w.writerows(rows)' > "$stage/data/episodes.csv"
"$PY" -c 'import json, sys; json.dump({"runs": [r for p in sorted(sys.argv[1:]) for r in json.load(open(p))["runs"]]}, sys.stdout, indent=1)' \
  "$WORK"/runs/*/summary.json > "$stage/data/runs.json"
"$PY" -c 'import json, sys; json.dump(json.load(open(sys.argv[1]))["claims"], sys.stdout, indent=1)' "$WORK/report/report.json" \
  > "$stage/data/claims.json"
for curve in "$WORK"/runs/train_*/learning_curve.csv; do cp "$curve" "$stage/data/learning_curves/$(basename "$(dirname "$curve")").csv"; done
cp "$WORK/runs/detectors.jsonl" "$WORK/runs/bench_detect.jsonl" "$WORK/report/report.json" "$stage/data/"
[[ -f "$WORK/runs/video/episode.mp4" ]] && cp "$WORK/runs/video/episode.mp4" "$stage/"
crack_map=$(compgen -G "$WORK/runs/video/*/crack_map/crack_map.png" | LC_ALL=C sort | head -n 1 || true)
[[ -n "$crack_map" ]] && cp "$crack_map" "$stage/crack_map.png"
awk -F'\t' '{print "# " $1; print $3}' "$WORK/runs/jobs.tsv" | sed -E "s|$WORK|\$WORK|g; s|$ROOT/||g; s/[[:space:]]+/ /g; s/ $//" \
  > "$WORK/runs/commands.txt"
machine="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1), $(getconf _NPROCESSORS_ONLN) cores, \
$(awk '/^MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo) RAM, $(. /etc/os-release && echo "$PRETTY_NAME")"
"$PY" "$ROOT/scripts/results_report.py" --runs "$WORK/runs" --report "$WORK/report" --out "$stage" --root "$ROOT" \
  --train-steps "$TRAIN_STEPS" --train-seed "$TRAIN_SEED" --wall-seconds $(( $(date +%s) - start )) --jobs "$JOBS" \
  --machine "$machine" --commit "$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo '?')"
mkdir -p "$OUT"
for d in tables figures data; do rm -rf "$OUT/$d.old"; [[ -d "$OUT/$d" ]] && mv "$OUT/$d" "$OUT/$d.old"; mv "$stage/$d" "$OUT/$d"; rm -rf "$OUT/$d.old"; done
for f in "$stage"/*; do [[ -f "$f" ]] && mv "$f" "$OUT/"; done
# README.md's headline table comes from the results it describes (only those in the repository).
if [[ "$OUT" -ef "$ROOT/results" ]]; then "$PY" "$ROOT/scripts/results_report.py" --report "$OUT/data" --readme "$ROOT/README.md"; fi
echo "make_results.sh: wrote $OUT in $(( $(date +%s) - start )) s" >&2
