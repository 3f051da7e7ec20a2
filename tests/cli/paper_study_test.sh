#!/usr/bin/env bash
# tools/study/paper_study.py end to end (issue 31) on two small study sweeps of its own (--sweeps):
# one axis (the step duration) and one map (two axes), each paper-old against paper-new over
# seeds 1-2 on 3 s of flat_10_steps: it states the run count, writes a `wpg study --csv` table per
# sweep whose intervals at Holm's level hold the 95 % ones and exclude zero exactly where the
# verdict is helps or hurts, a markdown table per sweep, and draws the axis plot and the map; unknown names and an empty sweeps
# directory exit 2. With --slurm (label `cluster`, needs root and `tools/setup --cluster`): the same
# through a one-node Slurm on localhost, every sweep a job array.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
study="$root/tools/study/paper_study.py"
slurm=()
if [ "${3:-}" = "--slurm" ]; then
  cluster="$work/cluster"
  trap '"$root/tools/cluster/local-slurm" stop "$cluster" >/dev/null 2>&1; rm -rf "$work"' EXIT
  "$root/tools/cluster/local-slurm" start "$cluster" >"$work/start" 2>&1
  check "a one-node Slurm starts" test $? -eq 0
  export SLURM_CONF="$cluster/slurm.conf"
  slurm=(--slurm)
fi
mkdir -p "$work/sweeps"
for kind in axis map; do
  ticks="[0]"
  [ "$kind" = axis ] && ticks=""
  {
    echo "format: wpg-sweep 1"
    echo "name: paper_tiny_$kind"
    echo "scenario: $root/scenarios/flat_10_steps.yaml"
    echo "sensors: $root/models/lola/sensors.yaml"
    echo "until: 3.0"
    echo "axes:"
    echo "  - {name: method, method: [paper-old, paper-new]}"
    [ -n "$ticks" ] && echo "  - {name: actuator_ticks, file: sensors, path: \"delay.actuator_ticks\", values: $ticks}"
    echo "  - {name: step_s, file: scenario, path: \"steps[*].duration\", values: [0.8, 1.0]}"
    echo "  - {name: seed, file: sensors, path: \"seed\", values: [1, 2]}"
  } >"$work/sweeps/paper_tiny_$kind.yaml"
done

"$python" "$study" "$wpg" "$work/out" --sweeps "$work/sweeps" --jobs 2 "${slurm[@]}" >"$work/log" 2>&1
rc=$?
cat "$work/log"
check "exit 0 (got $rc)" test $rc -eq 0
check "the run count and wall time" grep -qE "^study +2 sweeps, 16 closed-loop runs, [0-9]+ s wall" "$work/log"
for kind in axis map; do
  table="$work/out/paper_tiny_$kind.csv"
  check "$kind: a table" test -s "$table"
  check "$kind: both cells, every metric" test "$(grep -c ',max_torso\[deg\],paper-new,' "$table")" -eq 2
  check "$kind: the interval at Holm's level holds the 95 % one, and excludes zero exactly where the verdict is helps or hurts" \
    "$python" - "$table" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["metric"] not in ("walked", "with_violations") and int(r["pairs"]) >= 2]
ok = bool(rows)
for r in rows:
    low, high, lo, hi = (float(r[k]) for k in ("low", "high", "low_holm", "high_holm"))
    ok &= lo <= low + 1e-9 and hi >= high - 1e-9
    ok &= (lo <= 0.0 <= hi) == (r["verdict"] == "cannot be told apart")
sys.exit(0 if ok else 1)
PY
done
check "the axis table: a row per cell, the survival and an interval per metric" \
  test "$(grep -cE '^\| step_s=[0-9.]+ \| [0-9]/2, [0-9]/2 \| .*\[.*\]' "$work/out/paper_tiny_axis.md")" -eq 2
check "the axis plot" test -s "$work/out/paper_tiny_axis.png"
check "the map" test -s "$work/out/map.png"
if [ ${#slurm[@]} -gt 0 ]; then
  check "the runs went through Slurm" test -n "$(ls "$work/out/paper_tiny_axis/slurm" 2>/dev/null)"
  "$root/tools/cluster/local-slurm" stop "$cluster" >/dev/null 2>&1
else
  "$python" "$study" "$wpg" "$work/other" --sweeps "$work/sweeps" --only paper_nothing >"$work/bad" 2>&1
  check "an unknown --only: exit 2" test $? -eq 2
  check "... named" grep -q "paper_nothing" "$work/bad"
  mkdir "$work/empty"
  "$python" "$study" "$wpg" "$work/other" --sweeps "$work/empty" >"$work/bad" 2>&1
  check "no sweep: exit 2" test $? -eq 2
  check "... named" grep -q "no paper_\*.yaml sweep" "$work/bad"
fi
[ "$failures" -eq 0 ]
