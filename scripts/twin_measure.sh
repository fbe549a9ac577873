#!/usr/bin/env bash
# The digital twin's figures (docs/twin.md): a campaign of 6 surveys 90 days apart on the shipped
# bridge (default traffic, lawnmower policy) for each of five seeds the tests do not use, then the
# change report; prints each campaign's tracking.json headline, the figures pooled over the
# campaigns, and the wall time of each campaign (ingests included) and report.
#
#   scripts/twin_measure.sh            # build dir "build", seeds 101 202 303 404 505
#   SEEDS="7 8" OUT=/tmp/twin scripts/twin_measure.sh
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${BUILD:-build}"
[[ "$BUILD" = /* ]] || BUILD="$ROOT/$BUILD"
TWIN="$BUILD/apps/shm_twin"
SEEDS="${SEEDS:-101 202 303 404 505}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
if [[ ! -x "$TWIN" ]]; then
  echo "twin_measure.sh: $TWIN not found; build it first: cmake --build $BUILD -j2 --target app_shm_twin" >&2
  exit 2
fi
OUT="${OUT:-$(mktemp -d)}"
mkdir -p "$OUT"

for s in $SEEDS; do
  rm -rf "$OUT/T$s.gpkg" "$OUT/D$s" "$OUT/R$s"
  /usr/bin/time -f "%e" -o "$OUT/time$s" "$TWIN" campaign "$OUT/T$s.gpkg" --surveys 6 --interval-days 90 \
    --out "$OUT/D$s" --policy lawnmower --seed "$s" --quiet
  /usr/bin/time -f "%e" -o "$OUT/rtime$s" "$TWIN" report "$OUT/T$s.gpkg" --out "$OUT/R$s" --quiet
done

/usr/bin/python3 - "$OUT" $SEEDS <<'PY'
import json, statistics, sys
out, seeds = sys.argv[1], sys.argv[2:]
multi = switches = born_found = recalled = false_new = later = 0
errors, all_widths = [], []
for s in seeds:
    j = json.load(open(f"{out}/D{s}/tracking.json"))
    wall = float(open(f"{out}/time{s}").read()); rwall = float(open(f"{out}/rtime{s}").read())
    print(f"seed {s}: identity_switch_fraction {j['identity_switch_fraction']:.3f} "
          f"({j['identity_switches']}/{j['real_cracks_found_in_2_or_more_surveys']}), new_crack_recall "
          f"{j['new_crack_recall']} ({j['new_cracks_found']} found), false_new_cracks_per_survey "
          f"{j['false_new_cracks_per_survey']:.2f}, growth_rate_error {j['growth_rate_error']} "
          f"({j['growth_cracks']} cracks); campaign {wall:.1f} s, report {rwall:.1f} s")
    multi += j["real_cracks_found_in_2_or_more_surveys"]; switches += j["identity_switches"]
    born_found += j["new_cracks_found"]; recalled += round((j["new_crack_recall"] or 0) * j["new_cracks_found"])
    false_new += j["false_new_cracks"]; later += j["surveys"] - 1
    errors += [g["relative_error"] for g in j["growth"] if g["width_sightings"] >= 3]
    all_widths += [g["relative_error"] for g in j["growth"]]
print(f"pooled over {len(seeds)} campaigns: identity switches {switches}/{multi} = {switches / multi:.3f}; "
      f"new-crack recall {recalled}/{born_found}; false new cracks {false_new}/{later} surveys = {false_new / later:.2f} "
      f"per survey; growth rate error median {statistics.median(errors):.3f} over {len(errors)} cracks, "
      f"{sum(e <= 0.25 for e in errors)}/{len(errors)} within 25 %; all widths (narrow cracks score 1): median "
      f"{statistics.median(all_widths):.3f} over {len(all_widths)} cracks, {sum(e <= 0.25 for e in all_widths)} within 25 %")
PY
