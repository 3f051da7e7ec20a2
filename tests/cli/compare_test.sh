#!/usr/bin/env bash
# `wpg compare` end to end on the platform (issue 31): methods by name over paired seeds; a row per
# method and seed in --csv, each method with every seed; the statistics printed; its numbers are
# those `wpg sim` prints for the same method and seed (one metrics module, deterministic runs);
# --ablation's table; --sensors ideal; --joints rigid; bad input exits 2 with a message. Two seeds
# at most, for CI's time.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
platform="$root/scenarios/platform_12_5cm.yaml"
file_seed="$(sed -n 's/^seed: *\([0-9]*\).*/\1/p' "$root/models/lola/sensors.yaml")"

# The default: paper-old against paper-new, here over 2 seeds.
"$wpg" compare "$platform" --seeds 2 --csv "$work/compare.csv" >"$work/compare" 2>&1
rc=$?
cat "$work/compare" "$work/compare.csv"
check "compare: no fall (exit 0 or 6, got $rc)" walked $rc
check "compare: a verdict line per run" test "$(grep -c '^verdict  .*, seed [0-9]*: walked' "$work/compare")" -eq 4
check "compare --csv: a row per method and seed" test "$(($(wc -l <"$work/compare.csv") - 1))" -eq 4
for method in paper-old paper-new; do
  check "$method: the seeds $file_seed and $((file_seed + 1))" test "$(awk -F, -v m="$method" \
    'NR > 1 && $1 == m { printf "%s ", $6 }' "$work/compare.csv")" = "$file_seed $((file_seed + 1)) "
done
check "the statistics: paired, with an interval" grep -q "paired by seed, its 95 % t interval" "$work/compare"
check "a difference line per metric" test "$(grep -c -- '- paper-old: ' "$work/compare")" -eq 9
check "the runs' cost printed" grep -qE "^runs +4 closed-loop runs on [0-9]+ threads" "$work/compare"
row() { awk -F, -v m="$1" -v s="$2" -v c="$3" 'NR == 1 { for (i = 1; i <= NF; ++i) k[$i] = i }
  NR > 1 && $1 == m && $6 == s { print $k[c] }' "$work/compare.csv"; }
check "paper-old: cubic, stretched, 2 steps, as planned" test \
  "$(awk -F, 'NR > 1 && $1 == "paper-old" { print $2, $3, $4, $5; exit }' "$work/compare.csv")" = \
  "cubic stretched 2 as-planned"
# The same run as wpg sim with the method's options and the second seed.
s2=$((file_seed + 1))
"$wpg" sim "$platform" --collocation cubic --vertical stretched --horizon 2 --zmp-ends as-planned --seed $s2 \
  --summary "$work/sim_old.csv" >/dev/null 2>&1
for column in "max_up[deg]" "max_down[deg]" "knee_reserve[rad]" "ankle_reserve[rad]" "zmp_rms[mm]"; do
  check "$column: compare paper-old seed $s2 = sim" test "$(row paper-old $s2 "$column")" = \
    "$(csv_value "$work/sim_old.csv" "$column")"
done

# One collocation mode alone, one seed: the testbed's own settings otherwise, = wpg sim.
"$wpg" compare "$platform" --methods cubic,quintic --seeds 1 --seed 7 --csv "$work/modes.csv" >"$work/modes" 2>&1
rc=$?
check "compare cubic,quintic: no fall (got $rc)" walked $rc
value() { csv_value "$work/modes.csv" "$2" method "$1"; }
check "--seed 7 recorded" test "$(value quintic seed)" = 7
for mode in cubic quintic; do
  "$wpg" sim "$platform" --collocation "$mode" --seed 7 --summary "$work/sim_$mode.csv" >/dev/null 2>&1
  for column in "max_up[deg]" "knee_reserve[rad]" "zmp_rms[mm]" "landing[mm]"; do
    check "$column: compare = sim ($mode, seed 7)" test "$(value "$mode" "$column")" = \
      "$(csv_value "$work/sim_$mode.csv" "$column")"
  done
done
check "another seed, another ZMP RMS" test "$(value quintic "zmp_rms[mm]")" != "$(row paper-new $file_seed "zmp_rms[mm]")"
check "one seed: no interval" grep -q "fewer than 2 pairs walked: no interval" "$work/modes"
for bad in -1 1.5 x; do
  "$wpg" sim "$platform" --seed "$bad" >"$work/bad_seed" 2>&1
  check "sim --seed $bad: exit 2" test $? -eq 2
  check "sim --seed $bad: the message" grep -q -- "--seed" "$work/bad_seed"
done

# --ablation: the 2 x 2 x 2 table and wpg beside it, one seed; its quintic/limits/whole-walk row is
# paper-new (the same run).
"$wpg" compare "$platform" --ablation --seeds 1 --csv "$work/ablation.csv" >"$work/ablation" 2>&1
rc=$?
check "ablation: no fall (got $rc)" walked $rc
cat "$work/ablation"
check "ablation: eight combinations and wpg" test "$(($(wc -l <"$work/ablation.csv") - 1))" -eq 9
ablation() { csv_value "$work/ablation.csv" "$2" method "$1"; }
check "ablation: quintic/limits/whole-walk = paper-new (seed $file_seed)" \
  test "$(ablation quintic/limits/whole-walk 'max_up[deg]')" = "$(row paper-new $file_seed 'max_up[deg]')"
check "ablation: cubic/stretched/2-steps = paper-old (seed $file_seed)" \
  test "$(ablation cubic/stretched/2-steps 'knee_reserve[rad]')" = "$(row paper-old $file_seed 'knee_reserve[rad]')"
check "ablation: wpg corrects the ZMP ends" test "$(ablation wpg zmp_ends)" = corrected

"$wpg" compare "$platform" --sensors ideal --seeds 1 >"$work/ideal" 2>&1
rc=$?
check "ideal sensors: no fall (got $rc)" walked $rc
check "ideal sensors: says so" grep -q "sensors ideal" "$work/ideal"

"$wpg" compare "$platform" --methods cubic,quintic --seeds 1 --joints rigid --csv "$work/rigid.csv" >"$work/rigid" 2>&1
rc=$?
check "rigid joints: no fall (got $rc)" walked $rc
check "rigid joints: other torso errors than the elastic robot" \
  test "$(csv_value "$work/rigid.csv" 'max_up[deg]' method quintic)" != "$(row paper-new $file_seed 'max_up[deg]')"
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
bad_input "unknown method" "unknown method 'paper-older'" --methods paper-old,paper-older
bad_input "a method twice" "'wpg' twice" --methods wpg,wpg
bad_input "no seeds" "seeds: Value 0 not in range 1" --seeds 0
bad_input "--ablation with --methods" "excludes" --ablation --methods wpg
"$wpg" compare "$platform" --log "$work/x.csv" >"$work/out" 2>&1
check "option of another command: exit 2" test $? -eq 2

[ "$failures" -eq 0 ]
