#!/usr/bin/env bash
# `wpg sweep` end to end on a small sweep (2 modes x 2 pushes, 0.8 s of walking each): one row per
# run in results.csv, each the metrics `wpg sim` prints for that run's files; resuming redoes only
# the missing run; two shards merged by --collect give the same rows; a run that cannot start is
# one failed row; another sweep in the same directory is refused.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
small_sweep "$work/small.yaml" small
sed 's/until: 0.8/until: 0.6/' "$work/small.yaml" >"$work/other.yaml"

"$wpg" sweep "$work/small.yaml" --out "$work/out" --jobs 2 >"$work/log" 2>&1
check "sweep exits 0" test $? -eq 0
cat "$work/log"
check "progress lines with ETA" grep -q '4/4 runs done (0 fell, 0 walked with violations, 0 failed).*ETA' "$work/log"
check "results.csv: a header and four rows" test "$(wc -l <"$work/out/results.csv")" -eq 5
check "results.csv: run, axes, status, metrics" \
  grep -q '^run,mode,push_y,status,fell,fall_time\[s\]' "$work/out/results.csv"
check "results.csv: all ok" test "$(grep -c ',ok,no,' "$work/out/results.csv")" -eq 4
check "survival summary per mode" grep -q '^survived          push_y, quintic:  0 1/1  40 1/1' "$work/log"
check "survival plot" test -s "$work/out/survival.png"
check "margin per mode" grep -q "^margin            push_y, quintic: survived from <= 0 (the sweep's end) to >= 40" "$work/log"
check "no fall map with one numeric axis" test ! -e "$work/out/fall_map.png"

# A run that walks with violations is a result like a fall: status violated, counted in the
# progress line.
cat >"$work/violated.yaml" <<YAML
format: wpg-sweep 1
name: violated
scenario: $root/scenarios/flat_10_steps.yaml
sensors: ideal
until: 0.4
axes:
  - {name: bound, file: scenario, path: "expect.quintic.max_torso_error_deg", values: [0.00001, 30]}
YAML
"$wpg" sweep "$work/violated.yaml" --out "$work/violated" --jobs 2 >"$work/vlog" 2>&1
check "a sweep with violations exits 0" test $? -eq 0
check "violations: the progress line counts them" \
  grep -q '2/2 runs done (0 fell, 1 walked with violations, 0 failed)' "$work/vlog"
check "violations: status violated, then ok" \
  test "$(tail -n 2 "$work/violated/results.csv" | cut -d, -f3 | tr '\n' ' ')" = "violated ok "

# Run 3 (quintic, 40 N) is the metrics wpg sim gives for its files (deterministic runs; the last
# column, the real-time factor, is wall-clock time and left out of every comparison).
"$wpg" sim "$work/out/runs/000003/scenario.yaml" --sensors ideal --collocation quintic --until 0.8 \
  --summary "$work/direct.csv" >/dev/null 2>&1
check "a row is wpg sim's summary of that run" \
  test "$(sed -n 5p "$work/out/results.csv" | cut -d, -f5-20)" = "$(sed -n 2p "$work/direct.csv" | cut -d, -f1-16)"

# Each run's command.txt is the command that repeats it, its mode included: run again, it writes the
# same summary.
# Run 1 is cubic, and its scenario file says quintic.
check "command.txt: the run's mode" grep -q -- ' --collocation cubic ' "$work/out/runs/000001/command.txt"
command="$(cat "$work/out/runs/000001/command.txt")"
rm "$work/out/runs/000001/summary.csv"
(eval "\"\$wpg\" ${command#wpg }") >/dev/null 2>&1
check "command.txt runs" test $? -eq 0
check "command.txt repeats the run" \
  test "$(sed -n 3p "$work/out/results.csv" | cut -d, -f5-20)" = "$(sed -n 2p "$work/out/runs/000001/summary.csv" | cut -d, -f1-16)"

# Resume: a run without its summary is redone, the others are kept.
cp "$work/out/results.csv" "$work/first.csv"
rm "$work/out/runs/000001/summary.csv"
"$wpg" sweep "$work/small.yaml" --out "$work/out" >"$work/log2" 2>&1
check "resume exits 0" test $? -eq 0
check "resume: one run to do" grep -q '4 runs, 1 to do' "$work/log2"
check "resume: the same results" test "$(cut -d, -f1-20 "$work/first.csv")" = "$(cut -d, -f1-20 "$work/out/results.csv")"

# Ctrl-C in the middle: the runs in flight are stopped and left undone, the finished ones kept;
# the same command again does only the rest.
sed 's/until: 0.8/until: 3.0/' "$work/small.yaml" >"$work/long.yaml"
"$wpg" sweep "$work/long.yaml" --out "$work/stopped" --jobs 1 >"$work/stoplog" 2>&1 &
pid=$!
for _ in $(seq 200); do [ -s "$work/stopped/runs/000000/summary.csv" ] && break; sleep 0.1; done
kill -INT "$pid"
wait "$pid"
check "interrupted sweep: exit 130" test $? -eq 130
kept="$(ls "$work"/stopped/runs/*/summary.csv 2>/dev/null | wc -l)"
check "interrupted sweep: some runs kept, not all" test "$kept" -ge 1 -a "$kept" -lt 4
check "interrupted sweep: no failed run recorded" test -z "$(ls "$work"/stopped/runs/*/status 2>/dev/null)"
"$wpg" sweep "$work/long.yaml" --out "$work/stopped" --jobs 2 >"$work/stoplog2" 2>&1
check "resumed after Ctrl-C: exit 0" test $? -eq 0
check "resumed after Ctrl-C: only the rest to do" grep -q "4 runs, $((4 - kept)) to do" "$work/stoplog2"
check "resumed after Ctrl-C: four ok rows" test "$(grep -c ',ok,no,' "$work/stopped/results.csv")" -eq 4

# Shards: 0/2 and 1/2 into one directory, merged by --collect.
"$wpg" sweep "$work/small.yaml" --out "$work/sharded" --shard 0/2 >/dev/null 2>&1
check "shard 0/2 exits 0" test $? -eq 0
check "shard 0/2 did its half" test "$(ls "$work/sharded/runs" | wc -l)" -eq 2
"$wpg" sweep "$work/small.yaml" --out "$work/sharded" --shard 1/2 >/dev/null 2>&1
"$wpg" sweep --collect "$work/sharded" >"$work/collect" 2>&1
check "collect exits 0" test $? -eq 0
check "collected rows = the local run's" \
  test "$(cut -d, -f1-20 "$work/sharded/results.csv")" = "$(cut -d, -f1-20 "$work/first.csv")"

# A run that cannot start (a negative step duration) is a failed row; the sweep exits 1.
sed 's|values: \[0, 40\]|values: [0, 40]}\n  - {name: dur, file: scenario, path: "steps[0].duration", values: [0.8, -1]|' \
  "$work/small.yaml" >"$work/bad.yaml"
"$wpg" sweep "$work/bad.yaml" --out "$work/bad" >"$work/badlog" 2>&1
check "failed runs: exit 1" test $? -eq 1
check "failed runs: four failed rows" test "$(grep -c ',failed' "$work/bad/results.csv")" -eq 4
check "failed runs: the reason kept" grep -q 'exit 2' "$work/bad/runs/000001/status"

# Relative paths (the sweep file and its scenario, from another directory): the copy in DIR names
# them absolutely, so --collect works from anywhere.
mkdir -p "$work/rel"
cp "$root/sweeps/base/push_flat.yaml" "$work/rel/base.yaml"
sed -e "s|scenario: .*|scenario: base.yaml|" -e 's|values: \[0, 40\]|values: [0]|' "$work/small.yaml" >"$work/rel/small.yaml"
(cd "$work" && "$wpg" sweep rel/small.yaml --out relout >/dev/null 2>&1)
check "relative paths: the sweep exits 0" test $? -eq 0
(cd / && "$wpg" sweep --collect "$work/relout" >/dev/null 2>&1)
check "relative paths: --collect from elsewhere" test $? -eq 0

"$wpg" sweep "$work/other.yaml" --out "$work/out" >"$work/out2" 2>&1
check "another sweep in the same directory: exit 2" test $? -eq 2
check "another sweep: named" grep -q 'holds another sweep' "$work/out2"
"$wpg" sweep "$work/small.yaml" >"$work/out3" 2>&1
check "no --out: exit 2" test $? -eq 2
[ "$failures" -eq 0 ]
