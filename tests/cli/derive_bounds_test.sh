#!/usr/bin/env bash
# tools/study/derive_bounds.py (the expect: bounds by rule, docs/results.md) end to end on one
# scenario and one key: a header, a separator and a row per mode whose derived bound is the rule's
# on the values the row shows (1.3 x the largest, no tighter than mean + 4 sd, rounded up to 0.1 mm;
# the row shows 3 significant digits, so the rule on what rounds to them)
# and whose largest value is a run's `wpg sim --seed` in that mode; the section it writes (a block
# per mode) is one wpg reads, with the bounds given; bad arguments exit 2; without --write no file
# changes.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
derive="$root/tools/study/derive_bounds.py"
flat="$root/scenarios/flat_10_steps.yaml"
before=$(md5sum "$flat")

/usr/bin/python3 "$derive" "$wpg" --only flat_10_steps --seeds 2 --keys max_zmp_tracking_rms_mm >"$work/table" 2>&1
check "derive exits 0" test $? -eq 0
check "a header, a separator and a row per mode" test "$(grep -c '^|' "$work/table")" -eq 4
for mode in quintic cubic; do
  row=$(grep "^| flat_10_steps | $mode |" "$work/table")
  check "the rule on the row's values ($row)" /usr/bin/python3 - "$row" <<'PY'
import math, re, sys
cells = [c.strip() for c in sys.argv[1].split("|")[1:-1]]
text = cells[3].split("–")[1]
largest = float(text)
mean, sd = (float(x) for x in re.split(r" ± ", cells[4]))
# The table shows the values to 3 significant digits: the rule on either end of what rounds to them.
half = 0.5 * 10 ** (math.floor(math.log10(abs(largest))) - 2)
rule = lambda x, m: math.ceil(max(1.3 * x, m + 4 * sd) * 10 - 1e-6) / 10
low, high = rule(largest - half, mean - half), rule(largest + half, mean + half)
sys.exit(0 if low - 1e-9 <= float(cells[6]) <= high + 1e-9 else 1)
PY
  values=""
  for seed in 1 2; do
    "$wpg" sim "$flat" --collocation "$mode" --seed "$seed" --summary "$work/$mode$seed.csv" >/dev/null 2>&1
    values="$values $(csv_value "$work/$mode$seed.csv" 'zmp_rms_walking[mm]')"
  done
  largest=$(/usr/bin/python3 -c "import sys; print('%.3g' % max(float(v) for v in sys.argv[1:]))" $values)
  check "$mode: the largest is wpg sim's ($largest)" sh -c "echo '$row' | grep -qF -- '–$largest |'"
done
# The section --write puts in a file: a block per mode, read by wpg (a copy of flat_10_steps).
cp "$flat" "$work/copy.yaml"
/usr/bin/python3 - "$root/tools/study" "$work/copy.yaml" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
import derive_bounds
bounds = {m: {k: (0.1 if k.startswith("min_") else 0.02) for k in derive_bounds.METRICS} for m in derive_bounds.MODES}
bounds["cubic"]["max_torso_error_deg"] = 0.03
derive_bounds.write(sys.argv[2], bounds, 8)
PY
"$wpg" check "$work/copy.yaml" --sensors ideal >"$work/copy_check" 2>&1
check "the written section parses, its bounds judged per mode" \
  grep -q 'flat_10_steps cubic: walked with violations: max_landing_error_mm .* > 0.02 .*max_torso_error_deg .* > 0.03' "$work/copy_check"
check "the written section: the other keys' lines are gone" test "$(grep -c 'max_torso_error_deg' "$work/copy.yaml")" -eq 2
check "without --write the scenario is unchanged" test "$(md5sum "$flat")" = "$before"
/usr/bin/python3 "$derive" "$wpg" --keys max_speed >"$work/out" 2>&1
check "an unknown key exits 2" test $? -eq 2
check "an unknown key is named" grep -qF "max_speed" "$work/out"
/usr/bin/python3 "$derive" "$wpg" --keys max_zmp_tracking_rms_mm --write >"$work/out" 2>&1
check "--write with --keys exits 2 (every bound is derived)" test $? -eq 2

[ "$failures" -eq 0 ]
