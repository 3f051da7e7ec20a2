#!/usr/bin/env bash
# wpg checks at run time that the MuJoCo it loaded is the one it was built on, the version pinned
# in tools/python-requirements.txt: with another mj_version() in the process (a preloaded stand-in
# saying 3.17.0) every command stops with exit 3, naming both versions and the library.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
other="$3"

"$wpg" --version >"$work/out" 2>&1
check "the pinned MuJoCo $mujoco_pinned is loaded and built on" grep -qF "(MuJoCo $mujoco_pinned, built on $mujoco_pinned)" "$work/out"
# ASan wants its runtime first among the preloaded libraries; the stand-in comes first here.
for command in --version "plan $root/scenarios/flat_10_steps.yaml"; do
  LD_PRELOAD="$other" ASAN_OPTIONS="${ASAN_OPTIONS:-}:verify_asan_link_order=0" "$wpg" $command >"$work/out" 2>&1
  rc=$?
  check "another MuJoCo: '$command' exits 3 (got $rc)" test "$rc" -eq 3
  check "another MuJoCo: '$command' names both versions and the library" \
    grep -qF "wpg was built on MuJoCo $mujoco_pinned but loaded MuJoCo 3.17.0 ($other)" "$work/out"
done

[ "$failures" -eq 0 ]
