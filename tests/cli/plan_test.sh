#!/usr/bin/env bash
# `wpg plan` end to end: a good plan writes its CSV; every kind of bad input exits with 2, says
# which file/line/field is wrong, and leaves no output file behind.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"

# A good plan.
"$wpg" plan "$root/scenarios/flat_10_steps.yaml" --csv "$work/flat.csv" --dt 0.02 >"$work/out" 2>&1
check "good plan exits 0" test $? -eq 0
check "prints the runtime table" grep -q "paper (i7-4770S, platform)" "$work/out"
check "prints the residual" grep -q "residual RMS" "$work/out"
check "prints the model ZMP check" grep -q "^model ZMP         max [0-9.]* mm from the planned ZMP at [0-9.]* s" "$work/out"
check "says where the model ZMP is against the support polygon" grep -qE "model ZMP (leaves|stays inside) the support polygon" "$work/out"
check "writes the csv header with units" grep -q "^t\[s\],phase,stance,left_x\[m\]" "$work/flat.csv"
rows=$(($(wc -l <"$work/flat.csv") - 1))
check "csv has one row per 0.02 s (0.3 s weight shift + 9 s -> 466 rows, got $rows)" test "$rows" -eq 466
check "no temporary file left" test ! -e "$work/flat.csv.partial"
"$wpg" plan "$root/scenarios/flat_10_steps.yaml" --collocation cubic >"$work/out" 2>&1
check "cubic collocation runs" grep -q "collocation       cubic" "$work/out"
# Every shipped scenario plans within its limits and consistent with its model, both modes (exit 0).
for file in "$root"/scenarios/*.yaml; do
  for mode in quintic cubic; do
    "$wpg" plan "$file" --collocation "$mode" >"$work/out" 2>&1
    check "$(basename "$file") $mode: exit 0, no violation" test $? -eq 0
  done
done
# A walk of the random-walk property (tests/property) whose legs cannot reach its second foothold
# (the feet 0.92 m apart): refused as bad input, the step and the limit named (it planned nonsense
# with exit 0 before).
"$wpg" plan "$root/tests/property/fixed/random_walk_81.yaml" --collocation cubic >"$work/out" 2>&1
check "random_walk_81: refused, exit 2" test $? -eq 2
check "random_walk_81: the step and the limit named" \
  grep -qE "random_walk_81.yaml.*: steps\[1\], t = [0-9.]+ s: the legs cannot reach the footholds" "$work/out"
# The paper's Stage 4 (no boundary corrections) is inconsistent at the ends, the default is not.
"$wpg" plan "$root/scenarios/platform_12_5cm.yaml" --summary "$work/corrected.csv" >"$work/out" 2>&1
corrected=$(csv_value "$work/corrected.csv" "model_zmp_max[mm]")
check "plan --summary: the printed maximum is the CSV's" \
  grep -q "^model ZMP         max $(printf '%.1f' "$corrected") mm" "$work/out"
"$wpg" plan "$root/scenarios/platform_12_5cm.yaml" --zmp-ends as-planned --summary "$work/as_planned.csv" >"$work/out" 2>&1
check "--zmp-ends as-planned: the plan breaks its consistency, exit 6" test $? -eq 6
check "--zmp-ends as-planned: the step and the limit named" \
  grep -qE "platform_12_5cm.yaml: steps\[0\], t = 0\.[0-9]+ s: the model ZMP is [0-9.]+ mm from the planned ZMP, beyond 25 mm" "$work/out"
asPlanned=$(csv_value "$work/as_planned.csv" "model_zmp_max[mm]")
check "--zmp-ends: corrected within 25 mm ($corrected), as-planned beyond 100 mm ($asPlanned)" \
  awk -v c="$corrected" -v a="$asPlanned" 'BEGIN { exit !(c != "" && a != "" && c <= 25 && a > 100) }'
# The previous method's vertical bound (the stretched knee, no lower limit) never overlaps; the
# exact limits do at a few control points of the platform.
"$wpg" plan "$root/scenarios/platform_12_5cm.yaml" --vertical limits --summary "$work/limits.csv" >"$work/out" 2>&1
check "--vertical limits: the limits overlap somewhere" test "$(csv_value "$work/limits.csv" limits_overlapping)" -gt 0
"$wpg" plan "$root/scenarios/platform_12_5cm.yaml" --vertical stretched --summary "$work/stretched.csv" >"$work/out" 2>&1
check "--vertical stretched: plans" test $? -eq 0
check "--vertical stretched: no lower limit, nothing overlaps" test "$(csv_value "$work/stretched.csv" limits_overlapping)" -eq 0

# Bad input: expect exit 2, a message with the given text, and no csv.
bad() {  # bad NAME TEXT SCENARIO-FILE [ARGS...]
  local name="$1" text="$2" file="$3"; shift 3
  rm -f "$work/bad.csv"
  "$wpg" plan "$file" --csv "$work/bad.csv" "$@" >"$work/out" 2>&1
  local rc=$?
  check "$name: exit code 2 (got $rc)" test $rc -eq 2
  check "$name: message names the problem" grep -qF -- "$text" "$work/out"
  check "$name: no output written" test ! -e "$work/bad.csv" -a ! -e "$work/bad.csv.partial"
}
scenario() { sed "$1" "$root/scenarios/flat_10_steps.yaml" >"$work/$2.yaml"; echo "$work/$2.yaml"; }

bad "missing file" "cannot open the file" "$work/none.yaml"
bad "unknown field" "bad_field.yaml:7:1: final_double_suport: unknown field" "$(scenario 's/final_double_support/final_double_suport/' bad_field)"
bad "wrong type" "steps[2].x: expected a number [m], got 'far'" "$(scenario '0,/x: 0.75/s//x: far/' bad_type)"
bad "NaN" "steps[0].duration: expected a finite number" "$(scenario '0,/duration: 0.8/s//duration: .nan/' bad_nan)"
bad "non-increasing time" "steps[1].duration: expected a number in [0.3, 10]" "$(scenario '0,/x: 0.45, y: 0.10,  duration: 0.8/s//x: 0.45, y: 0.10,  duration: -0.8/' bad_time)"
bad "out of reach" "out of leg reach" "$(scenario 's/x: 0.45, y: 0.10/x: 1.45, y: 0.10/' bad_reach)"
bad "feet overlap" "the feet overlap" "$(scenario 's/x: 0.45, y: 0.10/x: 0.15, y: -0.02/' bad_overlap)"
bad "crossing" "would cross the stance foot" "$(scenario 's/x: 0.45, y: 0.10/x: 0.45, y: -0.30/' bad_cross)"
bad "syntax" "YAML syntax error" "$(scenario 's/^start:/start: [/' bad_syntax)"
bad "unknown option" "was not expected: --fast" "$root/scenarios/flat_10_steps.yaml" --fast
bad "bad mode" "expected quintic or cubic" "$root/scenarios/flat_10_steps.yaml" --collocation linear
bad "bad zmp ends" "--zmp-ends: expected corrected or as-planned, got 'sideways'" "$root/scenarios/flat_10_steps.yaml" --zmp-ends sideways
bad "bad vertical" "--vertical: expected limits or stretched, got 'up'" "$root/scenarios/flat_10_steps.yaml" --vertical up
bad "bad dt" "--dt: expected a number" "$root/scenarios/flat_10_steps.yaml" --dt soon
bad "option of another command" "were not expected: x.mp4 --video" "$root/scenarios/flat_10_steps.yaml" --video x.mp4
timeout 30 "$wpg" sim "$root/scenarios/flat_10_steps.yaml" --time x --time "" --summary y >"$work/out" 2>&1
check "an empty argument: exit code 2 at once (CLI11 2.1.2 looped on this one)" test $? -eq 2
check "an empty argument: named" grep -q 'argument 6 is empty' "$work/out"
"$wpg" plan --collocation cubic >"$work/out" 2>&1
check "no scenario: exit code 2" test $? -eq 2
check "no scenario: named" grep -q "scenario is required" "$work/out"
# wpg sim: closed loop with a log, and its bad input.
"$wpg" sim "$root/scenarios/flat_10_steps.yaml" --until 1.5 --log "$work/sim.csv" >"$work/out" 2>&1
check "sim exits 0 without a fall" test $? -eq 0
check "sim prints the result" grep -q "result            no fall" "$work/out"
check "sim prints the torso error" grep -q "torso error       max |roll|" "$work/out"
check "sim log header names columns and units" grep -q "^t\[s\],com_plan_x\[m\]" "$work/sim.csv"
rows=$(($(wc -l <"$work/sim.csv") - 1))
check "sim log has one row per 1 ms step (1.5 s -> 1501 rows, got $rows)" test "$rows" -eq 1501
"$wpg" sim "$root/scenarios/flat_10_steps.yaml" --until soon >"$work/out" 2>&1
check "sim bad --until: exit code 2" test $? -eq 2

"$wpg" plan "$root/scenarios/flat_10_steps.yaml" --csv "$work/no/such/dir/out.csv" >"$work/out" 2>&1
check "unwritable csv: exit code 2" test $? -eq 2
check "unwritable csv: message" grep -q "out.csv: cannot write here: the directory .* does not exist" "$work/out"

# The scenario outlines of the README and docs/scenarios.md are scenarios wpg plans.
for doc in README.md docs/scenarios.md; do
  awk '/^```yaml/ { f = 1; next } /^```/ { if (f) exit } f' "$root/$doc" >"$work/outline.yaml"
  check "$doc: its scenario outline is one" grep -q '^format: wpg-scenario 1' "$work/outline.yaml"
  "$wpg" plan "$work/outline.yaml" >"$work/out" 2>&1
  check "$doc: its scenario outline plans (exit 0)" test $? -eq 0
done

# --version, COMMAND --help, and the exit codes the usage text documents.
"$wpg" --version >"$work/out" 2>&1
check "--version: exit 0" test $? -eq 0
check "--version: wpg and MuJoCo's (loaded, built on; the pinned $mujoco_pinned)" \
  grep -qE "^wpg [0-9]+\.[0-9]+\.[0-9]+ \(MuJoCo ${mujoco_pinned//./\\.}, built on ${mujoco_pinned//./\\.}\), data in " "$work/out"
check "--version: the build tree's wpg takes the source tree's data" grep -qF "data in $root" "$work/out"
# Each command's help is made from its declarations: its usage line, its options, the exit codes.
for command in plan sim compare snapshot report sweep; do
  "$wpg" "$command" --help >"$work/out" 2>&1
  check "$command --help: exit 0 and the usage" test $? -eq 0 -a -n "$(grep "^usage: wpg $command" "$work/out")"
  check "$command --help: the exit codes" grep -q '^exit codes: 0 done' "$work/out"
done
"$wpg" plan --help >"$work/out" 2>&1
for option in --collocation --zmp-ends --vertical --horizon --csv --dt --repeat --robot; do
  check "plan --help lists $option" grep -qE "^ +$option " "$work/out"
done
"$wpg" --help >"$work/out" 2>&1
check "the usage lists the exit codes" grep -q '^exit codes: 0 done; 1 the robot fell' "$work/out"

[ "$failures" -eq 0 ]
