#!/usr/bin/env bash
# The installed wpg at PREFIX, run with the source tree SOURCE hidden (check_install.cmake runs this
# in a mount namespace with an empty tmpfs over SOURCE, next to a copy of tests/cli/common.sh):
# every command finds its models, scenarios and scripts relative to its own executable, and the
# MuJoCo library in PREFIX/lib; WPG_PYTHON is a Python for the figures outside the hidden tree.
set -eu
prefix="$1"
source_tree="$2"
data="$prefix/share/wpg"
# The CLI tests' helpers, with the installed data in place of the source tree.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$prefix/bin/wpg" "$data"
cd "$work"
test ! -e "$source_tree/CMakeLists.txt" || { echo "the source tree is not hidden" >&2; exit 1; }
test ! -e "$source_tree/.venv" || { echo "the virtual environment is not hidden" >&2; exit 1; }
# The MuJoCo it runs with is the one in the prefix.
ldd "$wpg" | grep -F "libmujoco" | tee "$work/ldd.txt"
grep -qF "$prefix/bin/../lib/libmujoco.so" "$work/ldd.txt"
"$wpg" --version | tee "$work/version.txt"
grep -qF "data in $data" "$work/version.txt"
"$wpg" plan "$data/scenarios/flat_10_steps.yaml" --csv "$work/plan.csv"
test -s "$work/plan.csv"
"$wpg" sim "$data/scenarios/flat_10_steps.yaml" --until 0.5 --summary "$work/sim.csv"
test -s "$work/sim.csv"
"$wpg" report "$data/scenarios/flat_10_steps.yaml" --out "$work/report"
test -s "$work/report/index.html" && test -s "$work/report/fig7_torso_height.png"
small_sweep "$work/sweep.yaml" installed
"$wpg" sweep "$work/sweep.yaml" --out "$work/sweep" --jobs 2
test -s "$work/sweep/results.csv" && test -s "$work/sweep/survival.png"
echo "the installed wpg ran plan, sim, report and sweep from $prefix without the source tree"
