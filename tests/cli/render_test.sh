#!/usr/bin/env bash
# Headless rendering end to end: `wpg sim --video` makes an MP4 that ffprobe decodes to the
# expected frame count and size, `--frames` numbered PNGs, `wpg snapshot` one PNG; bad render
# input (no ffmpeg on PATH, an unwritable path, a frame larger than the off-screen buffer, bad
# options) exits with 2, says what is wrong and leaves nothing behind.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
flat="$root/scenarios/flat_10_steps.yaml"

# 1 s at 30 frames/s, 320 x 240: 30 frames.
"$wpg" sim "$flat" --until 1 --video "$work/one_second.mp4" --fps 30 --width 320 --height 240 >"$work/out" 2>&1
check "video run exits 0" test $? -eq 0
check "video summary line" grep -q "video             $work/one_second.mp4 (30 frames, 320 x 240 px" "$work/out"
probe=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height,codec_name \
  -of csv=p=0 "$work/one_second.mp4" 2>&1)
check "ffprobe decodes h264 320x240 with 30 frames (got '$probe')" test "$probe" = "h264,320,240,30"
check "no temporary video left" test ! -e "$work/one_second.mp4.partial" -a ! -e "$work/one_second.mp4.ffmpeg-log.partial"

# Frames: 0.5 s at 10 frames/s.
"$wpg" sim "$flat" --until 0.5 --frames "$work/frames" --fps 10 --width 160 --height 120 --camera side >"$work/out" 2>&1
check "frames run exits 0" test $? -eq 0
count=$(ls "$work/frames" | grep -c '^frame_[0-9]\{6\}\.png$')
check "5 numbered PNG frames (got $count)" test "$count" -eq 5
check "frames are PNG" sh -c "head -c 8 '$work/frames/frame_000000.png' | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'"
check "no temporary frame directory left" test ! -e "$work/frames.partial"

# Snapshot.
"$wpg" snapshot "$flat" --time 0.8 --out "$work/snap.png" --width 200 --height 100 --overlays zmp,com,text >"$work/out" 2>&1
check "snapshot exits 0" test $? -eq 0
size=$(ffprobe -v error -show_entries stream=width,height -of csv=p=0 "$work/snap.png" 2>&1)
check "snapshot is a 200x100 PNG (got '$size')" test "$size" = "200,100"

# Bad input: exit 2, the message, nothing written.
bad_input "no ffmpeg on PATH" "ffmpeg is not on PATH" "$work/nopath.mp4" \
  env PATH=/nonexistent "$wpg" sim "$flat" --until 0.2 --video "$work/nopath.mp4"
bad_input "unwritable video path" "does not exist" "$work/no/such/dir/v.mp4" \
  "$wpg" sim "$flat" --until 0.2 --video "$work/no/such/dir/v.mp4"
bad_input "frame over the off-screen buffer" "raise it from the command line with --offscreen 4000x3000" "$work/big.mp4" \
  "$wpg" sim "$flat" --until 0.2 --video "$work/big.mp4" --width 4000 --height 3000
bad_input "odd frame size for H.264" "even frame width and height" "$work/odd.mp4" \
  "$wpg" sim "$flat" --until 0.2 --video "$work/odd.mp4" --width 321 --height 240
bad_input "bad camera" "--camera: expected track, side, front or iso" "$work/cam.mp4" \
  "$wpg" sim "$flat" --until 0.2 --video "$work/cam.mp4" --camera top
bad_input "bad overlay" "--overlays: unknown overlay 'zmpp'" "$work/ov.mp4" \
  "$wpg" sim "$flat" --until 0.2 --video "$work/ov.mp4" --overlays zmp,zmpp
bad_input "render option without output" "need --video or --frames" "$work/none" \
  "$wpg" sim "$flat" --until 0.2 --width 640
bad_input "snapshot after the end" "is after the run's end" "$work/late.png" \
  "$wpg" snapshot "$flat" --time 99 --out "$work/late.png"
bad_input "snapshot unwritable" "does not exist" "$work/no/such/snap.png" \
  "$wpg" snapshot "$flat" --time 0.1 --out "$work/no/such/snap.png"

# Interrupted (SIGTERM) in the middle of a video: exit 130, nothing half-written left.
"$wpg" sim "$root/scenarios/platform_12_5cm.yaml" --video "$work/stopped.mp4" --width 320 --height 240 \
  >"$work/out" 2>&1 &
pid=$!
sleep 1.5
kill -TERM "$pid"
wait "$pid"
rc=$?
check "interrupted video: exit code 130 (got $rc)" test "$rc" -eq 130
check "interrupted video: says so" grep -q "interrupted" "$work/out"
check "interrupted video: nothing written" sh -c "! ls '$work/stopped.mp4'* >/dev/null 2>&1"

# A larger off-screen buffer asked for on the command line lets a large frame through.
"$wpg" snapshot "$flat" --time 0.1 --out "$work/wide.png" --width 2400 --height 200 --offscreen 2400x1080 >"$work/out" 2>&1
check "--offscreen raises the buffer" test $? -eq 0 -a -s "$work/wide.png"

[ "$failures" -eq 0 ]
