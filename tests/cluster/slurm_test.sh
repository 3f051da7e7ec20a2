#!/usr/bin/env bash
# `wpg sweep --slurm` through a real Slurm (label `cluster`): a one-node cluster on localhost
# (tools/cluster/local-slurm: munged, slurmctld, slurmd, a generated slurm.conf) runs a small sweep
# as a job array of two tasks; `wpg sweep --collect` merges the shards, and the rows equal those of
# the same sweep run locally (the last column, the real-time factor, is wall clock and left out).
# Everything the test started is stopped on exit. Needs root and `tools/setup --cluster`.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/../cli/common.sh" "$1" "$2"
cluster="$work/cluster"
trap '"$root/tools/cluster/local-slurm" stop "$cluster" >/dev/null 2>&1; rm -rf "$work"' EXIT

small_sweep "$work/small.yaml" cluster_check

"$root/tools/cluster/local-slurm" start "$cluster" >"$work/start" 2>&1
check "a one-node Slurm starts" test $? -eq 0
cat "$work/start"
export SLURM_CONF="$cluster/slurm.conf"

"$wpg" sweep "$work/small.yaml" --out "$work/local" --jobs 2 >/dev/null 2>&1
check "the local sweep exits 0" test $? -eq 0

"$wpg" sweep "$work/small.yaml" --out "$work/slurm" --slurm --tasks 2 >"$work/submit" 2>&1
check "submit exits 0" test $? -eq 0
cat "$work/submit"
job="$(sed -n 's/.* job \([0-9]*\);.*/\1/p' "$work/submit")"
check "a job id" test -n "$job"
for _ in $(seq 240); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.5
done
check "the job array finished" test -z "$(squeue -h -j "$job" 2>/dev/null)"
check "two task logs" test "$(ls "$work/slurm/slurm" | wc -l)" -eq 2
cat "$work/slurm/slurm/"task_*.txt
"$wpg" sweep --collect "$work/slurm" >"$work/collect" 2>&1
check "collect exits 0" test $? -eq 0
check "the cluster's rows = the local rows" \
  test "$(cut -d, -f1-20 "$work/slurm/results.csv")" = "$(cut -d, -f1-20 "$work/local/results.csv")"
check "four rows" test "$(wc -l <"$work/slurm/results.csv")" -eq 5

pids="$(cat "$cluster/slurmctld.pid" "$cluster/slurmd.pid" $(cat "$cluster/munged.pidfile" 2>/dev/null) 2>/dev/null)"
"$root/tools/cluster/local-slurm" stop "$cluster"
alive=0
for pid in $pids; do kill -0 "$pid" 2>/dev/null && alive=$((alive + 1)); done
check "the daemons it started are stopped" test "$alive" -eq 0
[ "$failures" -eq 0 ]
