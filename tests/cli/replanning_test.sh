#!/usr/bin/env bash
# Replanning from the command line (issue 14): a scenario with events replans by itself and says
# so in a line beginning `replanning` (count, median and max in ms); --replan and --horizon turn
# it on for any scenario; a run planned once prints no such line; bad values exit 2.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
flat="$root/scenarios/flat_10_steps.yaml"

"$wpg" sim "$root/scenarios/events_shorten_stop.yaml" --summary "$work/events.csv" >"$work/events" 2>&1
check "events: exit 0 (no fall)" test $? -eq 0
cat "$work/events"
check "events: a replanning line with count, median and max" \
  grep -qE '^replanning +[0-9]+ replans, WPG median [0-9.]+ ms, max [0-9.]+ ms' "$work/events"
check "events: more than five replans" test "$(csv_value "$work/events.csv" replans)" -gt 5
check "events: the walk stops early (6.10 s planned)" grep -q '6.10 s planned' "$work/events"

"$wpg" sim "$flat" --until 2 >"$work/once" 2>&1
check "planned once: no replanning line" bash -c "! grep -q '^replanning' '$work/once'"
"$wpg" sim "$flat" --until 2 --replan >"$work/replan" 2>&1
check "--replan: a replanning line" grep -q '^replanning' "$work/replan"
"$wpg" sim "$flat" --until 2 --horizon 2 >"$work/horizon" 2>&1
check "--horizon 2: a replanning line naming the horizon" grep -q '^replanning.*horizon 2 steps' "$work/horizon"

"$wpg" plan "$root/scenarios/command_walk.yaml" >"$work/plan" 2>&1
check "plan of a command scenario: its first horizon" test $? -eq 0

for bad in 1 2.5 x; do
  "$wpg" sim "$flat" --horizon "$bad" >"$work/out" 2>&1
  check "--horizon $bad: exit 2" test $? -eq 2
  check "--horizon $bad: named" grep -q -- '--horizon' "$work/out"
done
"$wpg" plan "$flat" --replan >"$work/out" 2>&1
check "plan --replan: exit 2 (does not apply)" test $? -eq 2
[ "$failures" -eq 0 ]
