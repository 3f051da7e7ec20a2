#!/usr/bin/env bash
# `wpg compare` end to end on the platform: both modes walk, the stepping-up and stepping-down
# rows are there and non-zero, and its numbers are those `wpg sim` prints for the same mode (one
# metrics module, deterministic runs); --sensors ideal works; --joints rigid simulates the rigid
# robot (other numbers than the default elastic one); bad input exits 2 with a message.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
platform="$root/scenarios/platform_12_5cm.yaml"

"$wpg" compare "$platform" >"$work/compare" 2>&1
check "compare exits 0 (no fall)" test $? -eq 0
cat "$work/compare"
row() { grep "$1" "$work/compare" | awk -v c="$2" '{print $c}'; }
for kind in up down; do
  check "stepping $kind: both modes non-zero" awk -v a="$(row "stepping $kind" 6)" -v b="$(row "stepping $kind" 8)" \
    'BEGIN { exit !(a > 0 && b > 0) }'
done

# The same numbers as wpg sim, mode by mode (knee and ankle reserves, ZMP tracking).
for mode in cubic quintic; do
  "$wpg" sim "$platform" --collocation "$mode" >"$work/sim_$mode" 2>&1
  check "sim $mode exits 0" test $? -eq 0
done
sim_knee() { grep '^reserves' "$work/sim_$1" | sed 's/.*knee \([0-9.]*\) rad.*/\1/'; }
sim_zmp() { grep '^ZMP tracking' "$work/sim_$1" | sed 's/.*RMS \([0-9.]*\) mm.*/\1/'; }
check "knee reserve: compare = sim (cubic)" test "$(row 'knee reserve' 3)" = "$(sim_knee cubic)"
check "knee reserve: compare = sim (quintic)" test "$(row 'knee reserve' 5)" = "$(sim_knee quintic)"
check "ZMP tracking: compare = sim (cubic)" test "$(row 'ZMP tracking' 4)" = "$(sim_zmp cubic)"
check "ZMP tracking: compare = sim (quintic)" test "$(row 'ZMP tracking' 6)" = "$(sim_zmp quintic)"

# --ablation: the 2 x 2 x 2 table, eight rows; its new-method row (quintic, limits, whole walk)
# and its cubic row are the runs above (one metrics module, deterministic runs).
"$wpg" compare "$platform" --ablation >"$work/ablation" 2>&1
check "ablation exits 0 (no fall)" test $? -eq 0
cat "$work/ablation"
check "ablation: eight combinations" test "$(grep -cE '^  (cubic|quintic) +(stretched|limits) ' "$work/ablation")" -eq 8
ablation_row() { grep -E "^  $1 +$2 +$3" "$work/ablation"; }
check "ablation: quintic/limits/whole walk torso up = compare's" \
  test "$(ablation_row quintic limits 'whole walk' | awk '{print $5}')" = "$(row 'stepping up' 8)"
check "ablation: cubic/limits/whole walk knee = compare's" \
  test "$(ablation_row cubic limits 'whole walk' | awk '{print $9}')" = "$(row 'knee reserve' 3)"
check "ablation: the horizon of 2 replans (other numbers)" \
  test "$(ablation_row quintic limits '2 steps' | awk '{print $5}')" != "$(ablation_row quintic limits 'whole walk' | awk '{print $5}')"

"$wpg" compare "$platform" --sensors ideal >"$work/ideal" 2>&1
check "ideal sensors: exit 0" test $? -eq 0
check "ideal sensors: says so" grep -q "sensors ideal" "$work/ideal"

"$wpg" compare "$platform" --joints rigid >"$work/rigid" 2>&1
check "rigid joints: exit 0" test $? -eq 0
check "rigid joints: other torso errors than the elastic robot" \
  test "$(grep 'stepping up' "$work/rigid")" != "$(grep 'stepping up' "$work/compare")"
printf 'format: wpg-model-error 1\njoint_stiffness_scale: 0.5\n' >"$work/soft.yaml"
"$wpg" sim "$platform" --model-error "$work/soft.yaml" --until 3 >"$work/out" 2>&1
check "softer joints: sim runs" test $? -eq 0

# Bad input: exit 2 and a message naming the problem. bad_input NAME PATTERN ARGS...: `wpg compare
# <platform> ARGS...` exits with 2 and its output matches the grep pattern.
bad_input() {
  local name="$1" pattern="$2"
  shift 2
  "$wpg" compare "$platform" "$@" >"$work/out" 2>&1
  check "$name: exit 2" test $? -eq 2
  check "$name: named" grep -q "$pattern" "$work/out"
}
bad_input "unknown --joints" "joints: expected elastic or rigid, got 'soft'" --joints soft
bad_input "stiffness scale on the rigid robot" "soft.yaml: joint_stiffness_scale.*no series-elastic" \
  --joints rigid --model-error "$work/soft.yaml"
printf 'format: wpg-model-error 1\njoint_stiffness_scale: 0\n' >"$work/zero.yaml"
bad_input "stiffness scale 0" "zero.yaml.*joint_stiffness_scale" --model-error "$work/zero.yaml"
bad_input "missing sensor file" "none.yaml" --sensors "$work/none.yaml"
printf 'format: wpg-sensors 1\nseed: 1\n' >"$work/short.yaml"
bad_input "incomplete sensor file" "short.yaml.*missing field 'encoders'" --sensors "$work/short.yaml"
printf 'format: wpg-model-error 1\nbodies:\n  tors: {mass_scale: 1.05}\n' >"$work/me.yaml"
bad_input "model error on an unknown body" "me.yaml.*no body 'tors'" --model-error "$work/me.yaml"
"$wpg" compare "$platform" --log "$work/x.csv" >"$work/out" 2>&1
check "option of another command: exit 2" test $? -eq 2

[ "$failures" -eq 0 ]
