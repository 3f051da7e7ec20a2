#!/usr/bin/env bash
# `wpg compare` end to end on the platform: both modes walk, the stepping-up and stepping-down
# rows are there and non-zero, and its numbers are those `wpg sim` prints for the same mode (one
# metrics module, deterministic runs); --sensors ideal works; --joints rigid simulates the rigid
# robot (other numbers than the default elastic one); bad input exits 2 with a message.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
platform="$root/scenarios/platform_12_5cm.yaml"

"$wpg" compare "$platform" --csv "$work/compare.csv" >"$work/compare" 2>&1
rc=$?
check "compare: no fall (exit 0 or 6, got $rc)" walked $rc
check "compare: a verdict line per mode, exit 6 only with violations" test "$(grep -c '^verdict  .*: walked' "$work/compare")" -eq 2 -a \
  \( $rc -eq 0 -o -n "$(grep '^verdict  .*: walked with violations: ' "$work/compare")" \)
cat "$work/compare" "$work/compare.csv"
check "compare --csv: a row per mode" test "$(($(wc -l <"$work/compare.csv") - 1))" -eq 2
value() { csv_value "$work/compare.csv" "$2" method "$1"; }
for kind in up down; do
  check "stepping $kind: both modes non-zero" awk -v a="$(value cubic "max_$kind[deg]")" \
    -v b="$(value quintic "max_$kind[deg]")" 'BEGIN { exit !(a > 0 && b > 0) }'
done
check "compare --csv: the seed of LOLA's sensor file" test "$(value cubic seed)" = \
  "$(sed -n 's/^seed: *\([0-9]*\).*/\1/p' "$root/models/lola/sensors.yaml")"

# --seed replaces the sensor file's seed: recorded, other noise (other numbers), the same seed the
# same numbers; anything but a whole number >= 0 is a usage error.
"$wpg" compare "$platform" --seed 7 --csv "$work/seed7.csv" >/dev/null 2>&1
rc=$?
check "compare --seed 7: no fall (got $rc)" walked $rc
check "compare --csv: seed 7 recorded" test "$(csv_value "$work/seed7.csv" seed method quintic)" = 7
check "another seed, another ZMP RMS" test "$(csv_value "$work/seed7.csv" "zmp_rms[mm]" method quintic)" != \
  "$(value quintic "zmp_rms[mm]")"
"$wpg" sim "$platform" --seed 7 --summary "$work/sim_seed7.csv" >/dev/null 2>&1
check "sim --seed 7: compare's numbers" test "$(csv_value "$work/sim_seed7.csv" "zmp_rms[mm]")" = \
  "$(csv_value "$work/seed7.csv" "zmp_rms[mm]" method quintic)"
for bad in -1 1.5 x; do
  "$wpg" sim "$platform" --seed "$bad" >"$work/bad_seed" 2>&1
  check "sim --seed $bad: exit 2" test $? -eq 2
  check "sim --seed $bad: the message" grep -q -- "--seed" "$work/bad_seed"
done

# The same metrics as wpg sim --summary, mode by mode (one metrics module, deterministic runs).
for mode in cubic quintic; do
  "$wpg" sim "$platform" --collocation "$mode" --summary "$work/sim_$mode.csv" >"$work/sim_$mode" 2>&1
  rc=$?
  check "sim $mode: no fall (got $rc)" walked $rc
  check "sim $mode: exit 6 if and only if its verdict names violations" \
    test "$([ $rc -eq 6 ] && echo yes)" = "$(grep -q '^verdict  *walked with violations: ' "$work/sim_$mode" && echo yes)"
  for column in "max_up[deg]" "max_down[deg]" "knee_reserve[rad]" "ankle_reserve[rad]" "zmp_rms[mm]" "landing[mm]"; do
    check "$column: compare = sim ($mode)" test "$(value "$mode" "$column")" = \
      "$(csv_value "$work/sim_$mode.csv" "$column")"
  done
done
# The printed table is made from the same rows.
check "the printed knee reserve is the CSV's (cubic)" \
  grep -qE "knee reserve +$(printf '%.3f' "$(value cubic 'knee_reserve[rad]')") rad" "$work/compare"

# --ablation: the 2 x 2 x 2 table, eight rows; its new-method row (quintic, limits, whole walk)
# and its cubic row are the runs above (one metrics module, deterministic runs).
"$wpg" compare "$platform" --ablation --csv "$work/ablation.csv" >"$work/ablation" 2>&1
rc=$?
check "ablation: no fall (got $rc)" walked $rc
cat "$work/ablation"
check "ablation: eight combinations" test "$(($(wc -l <"$work/ablation.csv") - 1))" -eq 8
ablation() { csv_value "$work/ablation.csv" "$2" method "$1"; }
check "ablation: quintic/limits/whole walk torso up = compare's" \
  test "$(ablation quintic/limits/whole-walk 'max_up[deg]')" = "$(value quintic 'max_up[deg]')"
check "ablation: cubic/limits/whole walk knee = compare's" \
  test "$(ablation cubic/limits/whole-walk 'knee_reserve[rad]')" = "$(value cubic 'knee_reserve[rad]')"
check "ablation: the horizon of 2 replans (other numbers)" \
  test "$(ablation quintic/limits/2-steps 'max_up[deg]')" != "$(ablation quintic/limits/whole-walk 'max_up[deg]')"
check "ablation: the horizon column" test "$(ablation cubic/stretched/2-steps 'horizon[steps]')" = 2

"$wpg" compare "$platform" --sensors ideal >"$work/ideal" 2>&1
rc=$?
check "ideal sensors: no fall (got $rc)" walked $rc
check "ideal sensors: says so" grep -q "sensors ideal" "$work/ideal"

"$wpg" compare "$platform" --joints rigid --csv "$work/rigid.csv" >"$work/rigid" 2>&1
rc=$?
check "rigid joints: no fall (got $rc)" walked $rc
check "rigid joints: other torso errors than the elastic robot" \
  test "$(csv_value "$work/rigid.csv" 'max_up[deg]' method quintic)" != "$(value quintic 'max_up[deg]')"
printf 'format: wpg-model-error 1\njoint_stiffness_scale: 0.5\n' >"$work/soft.yaml"
"$wpg" sim "$platform" --model-error "$work/soft.yaml" --until 3 >"$work/out" 2>&1
rc=$?
check "softer joints: sim runs (no fall, got $rc)" walked $rc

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
