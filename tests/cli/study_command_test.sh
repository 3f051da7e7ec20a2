#!/usr/bin/env bash
# `wpg study` end to end (issue 31): a sweep with a method axis runs each method with its planner
# options (paper-old: cubic, stretched, a 2-step horizon); the study prints the survival per cell
# (and the runs with violations) and writes a row per cell, metric and method whose paired
# difference is the one computed here from results.csv (awk, independently); a sweep without method and seed axes, and a directory
# without results, are input errors (exit 2).
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
cat >"$work/study.yaml" <<YAML
format: wpg-sweep 1
name: study_test
scenario: $root/scenarios/flat_10_steps.yaml
sensors: $root/models/lola/sensors.yaml
until: 3.0
axes:
  - {name: method, method: [paper-old, paper-new]}
  - {name: seed, file: sensors, path: "seed", values: [1, 2]}
YAML
"$wpg" sweep "$work/study.yaml" --out "$work/out" --jobs 2 >"$work/sweep.log" 2>&1
check "sweep: exit 0 (got $?)" test $? -eq 0
check "paper-old ran cubic" grep -q "cubic collocation" "$work/out/runs/000000/log.txt"
check "paper-old replanned (a 2-step horizon)" grep -q "^replanning" "$work/out/runs/000000/log.txt"
check "paper-new ran quintic" grep -q "quintic collocation" "$work/out/runs/000002/log.txt"

"$wpg" study "$work/out" --csv "$work/cells.csv" >"$work/study" 2>&1
rc=$?
cat "$work/study"
check "study: exit 0 (got $rc)" test $rc -eq 0
check "study: the survival of the one cell" grep -qE "all +walked: +paper-old 2/2 +paper-new 2/2" "$work/study"
check "study: two walked rows, two with_violations rows and eight metrics (the jerk is wpg compare's only)" \
  test "$(($(wc -l <"$work/cells.csv") - 1))" -eq 12
# The runs with violations per method, from results.csv.
for method in paper-old paper-new; do
  violated="$(awk -F, -v m="$method" 'NR == 1 { for (i = 1; i <= NF; ++i) k[$i] = i; next }
    $k["method"] == m && $k["status"] != "fell" && $k["violations"] > 0 { n++ } END { printf "%d", n }' "$work/out/results.csv")"
  check "study: $method's runs with violations ($violated of 2)" grep -q "^\"all\",with_violations,$method,.*,$violated/2\$" "$work/cells.csv"
done
# The paired difference of max_torso[deg], new - old over seeds 1 and 2, from results.csv.
expected="$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) k[$i] = i; next }
  { v[$k["method"] "," $k["seed"]] = $k["max_torso[deg]"] }
  END { printf "%.6f", ((v["paper-new,1"] - v["paper-old,1"]) + (v["paper-new,2"] - v["paper-old,2"])) / 2 }' \
  "$work/out/results.csv")"
got="$(awk -F, '$2 == "max_torso[deg]" { printf "%.6f", $10 }' "$work/cells.csv")"
# Within 1e-5 deg: results.csv and cells.csv carry 6 significant digits (5e-6 deg each for a
# torso error under 10 deg), so the last printed digit may differ by rounding.
check "study: the paired difference ($got) is the mean of the seeds' differences ($expected) within 1e-5 deg" \
  awk -v a="$got" -v b="$expected" 'BEGIN { d = a - b; exit !(d <= 1e-5 && d >= -1e-5) }'

"$wpg" study "$work/nothing" >"$work/out2" 2>&1
check "no results: exit 2" test $? -eq 2
check "no results: named" grep -q "nothing/results.csv: cannot be read" "$work/out2"
mkdir -p "$work/plain"
printf 'run,mode,status\n0,cubic,ok\n' >"$work/plain/results.csv"
"$wpg" study "$work/plain" >"$work/out3" 2>&1
check "no method axis: exit 2" test $? -eq 2
check "no method axis: named" grep -q "expected a sweep with axes named method" "$work/out3"

[ "$failures" -eq 0 ]
