#!/usr/bin/env bash
# tools/study/scenario_table.py (the scenario tables of docs/results.md) end to end on one scenario: a header,
# a separator and one row of seven cells whose torso error and drift-free ZMP RMS are those of `wpg sim`
# in each mode; an unknown scenario exits 2.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
table="$root/tools/study/scenario_table.py"
flat="$root/scenarios/flat_10_steps.yaml"

"$python" "$table" "$wpg" --joints rigid --only flat_10_steps >"$work/table" 2>&1
check "the table exits 0" test $? -eq 0
check "a header, a separator and one row" test "$(grep -c '^|' "$work/table")" -eq 3
row=$(grep '^| flat_10_steps |' "$work/table")
check "the row has seven cells" test "$(echo "$row" | tr -cd '|' | wc -c)" -eq 8
for mode in quintic cubic; do
  "$wpg" sim "$flat" --joints rigid --collocation "$mode" --summary "$work/$mode.csv" >/dev/null 2>&1
done
expected=$("$python" - "$work/quintic.csv" "$work/cubic.csv" <<'PY'
import csv, sys
q, c = (next(csv.DictReader(open(p))) for p in sys.argv[1:])
torso = lambda r: max(float(r["max_roll[deg]"]), float(r["max_pitch[deg]"]))
print(f"| flat_10_steps | {torso(q):.2f} / {torso(c):.2f} | {float(q['zmp_rms_walking[mm]']):.1f} / {float(c['zmp_rms_walking[mm]']):.1f} |")
PY
)
check "torso error and ZMP RMS are wpg sim's ('$expected')" test "${row#"$expected"}" != "$row"
"$python" "$table" "$wpg" --only no_such_scenario >"$work/out" 2>&1
check "an unknown scenario exits 2" test $? -eq 2
check "an unknown scenario is named" grep -qF "no scenario no_such_scenario" "$work/out"

[ "$failures" -eq 0 ]
