#!/usr/bin/env bash
# Faults in the middle of a run (issue 16): a disk that fills (a file-size limit, ulimit -f), an
# output directory that disappears, ffmpeg killed mid-video, SIGTERM while the report's figures are
# drawn, and physics that fail. Each ends with its exit code (4 I/O, 130 interrupted, 5 simulation
# failed), a message naming the output, and nothing under the final names, partial or whole.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
flat="$root/scenarios/flat_10_steps.yaml"
platform="$root/scenarios/platform_12_5cm.yaml"

# expect NAME CODE TEXT PATH: the last command's exit code, its message and that nothing is at PATH*.
expect() {
  check "$1: exit code $2 (got $rc)" test "$rc" -eq "$2"
  check "$1: message names the problem" grep -qF -- "$3" "$work/out"
  check "$1: nothing written at $4" sh -c "! ls -d '$4'* >/dev/null 2>&1"
}

# The process whose command line holds all the words given (from /proc; no procps needed).
process_with() {
  local cmdline pid
  for pid in $(ls /proc | grep -E '^[0-9]+$'); do
    cmdline=$(tr '\0' ' ' 2>/dev/null <"/proc/$pid/cmdline") || continue
    local all=1 word
    for word in "$@"; do [[ "$cmdline" == *"$word"* ]] || all=0; done
    if [ "$all" = 1 ] && [ "$pid" != "$$" ] && [[ "$cmdline" != *process_with* ]]; then echo "$pid"; return 0; fi
  done
  return 1
}

# wait_for PATH: up to 60 s until PATH exists.
wait_for() {
  for _ in $(seq 600); do [ -e "$1" ] && return 0; sleep 0.1; done
  return 1
}

# 1. The disk fills: files may not grow beyond 32 KiB (a smaller CSV, PNG or video fits).
(ulimit -f 32; "$wpg" plan "$flat" --csv "$work/full.csv" >"$work/out" 2>&1)
rc=$?
expect "plan --csv, disk full" 4 "full.csv: error while writing" "$work/full.csv"
(ulimit -f 32; "$wpg" sim "$flat" --until 0.5 --sensors ideal --log "$work/full_log.csv" >"$work/out" 2>&1)
rc=$?
expect "sim --log, disk full" 4 "full_log.csv: error while writing" "$work/full_log.csv"
(ulimit -f 32; "$wpg" sim "$flat" --until 2 --sensors ideal --video "$work/full.mp4" --width 320 --height 240 \
  >"$work/out" 2>&1)
rc=$?
expect "sim --video, disk full" 4 "full.mp4: ffmpeg" "$work/full.mp4"

# 2. The output directory disappears during the run.
mkdir "$work/gone"
"$wpg" sim "$platform" --sensors ideal --log "$work/gone/log.csv" >"$work/out" 2>&1 &
pid=$!
sleep 1
rm -rf "$work/gone"
wait "$pid"
rc=$?
expect "sim --log, directory removed" 4 "gone/log.csv: cannot write" "$work/gone"
"$wpg" sim "$platform" --sensors ideal --frames "$work/frames" --width 160 --height 120 >"$work/out" 2>&1 &
pid=$!
wait_for "$work/frames.partial/frame_000003.png"
# rm -rf races the writer: a frame written while it empties the directory leaves it in place (rmdir
# fails), and the run goes on unharmed (it failed so in CI on a loaded machine). Remove until gone.
until rm -rf "$work/frames.partial" 2>/dev/null && [ ! -e "$work/frames.partial" ]; do :; done
wait "$pid"
rc=$?
expect "sim --frames, staging directory removed" 4 "frames.partial/frame_" "$work/frames"

# 3. ffmpeg dies in the middle of a video.
"$wpg" sim "$platform" --sensors ideal --video "$work/killed.mp4" --width 320 --height 240 >"$work/out" 2>&1 &
pid=$!
wait_for "$work/killed.mp4.partial"
sleep 0.5
encoder=$(process_with ffmpeg killed.mp4)
check "ffmpeg found" test -n "$encoder"
kill -KILL "$encoder"
wait "$pid"
rc=$?
expect "sim --video, ffmpeg killed" 4 "killed.mp4: ffmpeg" "$work/killed.mp4"

# 4. SIGTERM while the report's figures are drawn: the drawing stops too, no report is left.
"$wpg" report "$flat" --out "$work/report" >"$work/out" 2>&1 &
pid=$!
wait_for "$work/report.partial/data"
drawing=""
for _ in $(seq 600); do drawing=$(process_with make_report.py "$work/report.partial") && break; sleep 0.05; done
check "the figures are being drawn" test -n "$drawing"
kill -TERM "$pid"
wait "$pid"
rc=$?
expect "report, SIGTERM" 130 "interrupted" "$work/report"
sleep 0.5
check "report, SIGTERM: the drawing stopped too" sh -c "! test -d /proc/$drawing || grep -q '^State:.*Z' /proc/$drawing/status"

# 5. Physics that fail: leg springs 100 times stiffer are unstable at the 1 ms step (their fastest
# mode grows; tests/sim/elastic_joints_test.cpp): MuJoCo meets a bad number and resets the state.
printf 'format: wpg-model-error 1\nbodies:\n  torso: {mass_scale: 1.0}\njoint_stiffness_scale: 100\n' >"$work/stiff.yaml"
(cd "$work" && "$wpg" sim "$flat" --sensors ideal --model-error stiff.yaml --summary stiff.csv >out 2>&1)
rc=$?
expect "sim, physics failed" 5 "simulation failed: " "$work/stiff.csv"
check "sim, physics failed: names the model and the step" \
  grep -q "lola_elastic.xml: the physics failed in the step from t = " "$work/out"
check "sim, physics failed: no MUJOCO_LOG.TXT left in the working directory" test ! -e "$work/MUJOCO_LOG.TXT"

echo "$failures failure(s)"
test "$failures" -eq 0
