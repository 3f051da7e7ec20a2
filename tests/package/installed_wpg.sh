#!/bin/sh
# The installed wpg at PREFIX, run with the source tree SOURCE hidden (check_install.cmake runs this
# in a mount namespace with an empty tmpfs over SOURCE): every command finds its models, scenarios
# and scripts relative to its own executable.
set -eu
prefix="$1"
source="$2"
data="$prefix/share/wpg"
out="$prefix/out"
mkdir -p "$out"
cd "$out"
test ! -e "$source/CMakeLists.txt" || { echo "the source tree is not hidden" >&2; exit 1; }
"$prefix/bin/wpg" --version | tee "$out/version.txt"
grep -qF "data in $data" "$out/version.txt"
"$prefix/bin/wpg" plan "$data/scenarios/flat_10_steps.yaml" --csv "$out/plan.csv"
test -s "$out/plan.csv"
"$prefix/bin/wpg" sim "$data/scenarios/flat_10_steps.yaml" --until 0.5 --summary "$out/sim.csv"
test -s "$out/sim.csv"
"$prefix/bin/wpg" report "$data/scenarios/flat_10_steps.yaml" --out "$out/report"
test -s "$out/report/index.html" && test -s "$out/report/fig7_torso_height.png"
cat >"$out/sweep.yaml" <<YAML
format: wpg-sweep 1
name: installed
scenario: $data/sweeps/base/push_flat.yaml
sensors: ideal
until: 0.3
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - {name: push_y, file: scenario, path: "disturbances.pushes[0].force[1]", values: [0, 40]}
YAML
"$prefix/bin/wpg" sweep "$out/sweep.yaml" --out "$out/sweep" --jobs 2
test -s "$out/sweep/results.csv" && test -s "$out/sweep/survival.png"
echo "the installed wpg ran plan, sim, report and sweep from $prefix without the source tree"
