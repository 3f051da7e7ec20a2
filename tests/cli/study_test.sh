#!/usr/bin/env bash
# tools/study/stiffness.py end to end on the platform with two stiffness scales: a CSV row per
# scale and one for the rigid robot, with torso errors > 0 for both modes, and a figure; bad
# arguments exit 2 and write nothing.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
study="$root/tools/study/stiffness.py"
platform="$root/scenarios/platform_12_5cm.yaml"

"$python" "$study" "$wpg" "$work" "$platform" --scales 1,2 >"$work/out" 2>&1
check "study exits 0" test $? -eq 0
cat "$work/out"
csv="$work/platform_12_5cm_stiffness.csv"
check "CSV written" test -s "$csv"
check "CSV: header + 2 elastic rows + 1 rigid" test "$(wc -l <"$csv")" -eq 4
check "CSV: the rigid row" grep -q "^rigid," "$csv"
check "CSV: torso errors > 0 in both modes" awk -F, 'NR > 1 && !($4 > 0 && $5 > 0) { bad = 1 } END { exit bad }' "$csv"
check "CSV: stiffer joints, another error" \
  test "$(awk -F, 'NR == 2 { print $4 }' "$csv")" != "$(awk -F, 'NR == 3 { print $4 }' "$csv")"
check "figure written" test -s "$work/platform_12_5cm_stiffness.png"

mkdir "$work/empty"
"$python" "$study" "$wpg" "$work/empty" "$platform" --scales 1,x >"$work/out" 2>&1
check "bad --scales: exit 2" test $? -eq 2
check "bad --scales: named" grep -q "scales" "$work/out"
check "bad --scales: nothing written" test -z "$(ls "$work/empty")"
"$python" "$study" "$wpg" "$work/none" "$platform" >"$work/out" 2>&1
check "missing output directory: exit 2" test $? -eq 2

[ "$failures" -eq 0 ]
