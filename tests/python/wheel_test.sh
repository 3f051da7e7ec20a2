#!/usr/bin/env bash
# `pip wheel .` makes a wheel that installs into a fresh virtual environment, beside the pinned
# mujoco and numpy alone, and works there without the source tree: the README's one-liner.
# Usage: wheel_test.sh ROOT PYTHON WORK   (PYTHON: the project's, with the build requirements)
set -euo pipefail
root=$1 python=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
# Debian's CMake first on PATH, deliberately (scikit-build-core takes the first cmake).
PATH="/usr/bin:$PATH" PIP_DISABLE_PIP_VERSION_CHECK=1 \
  "$python" -m pip wheel -q --no-build-isolation --no-deps -w "$work/dist" "$root"
wheel=$(ls "$work"/dist/wpg-*.whl)
echo "wheel: $wheel ($(du -h "$wheel" | cut -f1))"
if unzip -l "$wheel" | grep -q "libmujoco"; then echo "the wheel carries a libmujoco of its own" >&2; exit 1; fi
/usr/bin/python3 -m venv "$work/fresh"
# The runtime pins alone: mujoco and its packages, numpy.
grep -E '^(mujoco|mujoco-core|mujoco-studio|mujoco-studio-wasm|glfw|PyOpenGL|websockets|numpy)==' \
  "$root/tools/python-requirements.txt" | sed 's/ *#.*//' >"$work/runtime.txt"
PIP_DISABLE_PIP_VERSION_CHECK=1 "$work/fresh/bin/python" -m pip install -q --no-deps -r "$work/runtime.txt" "$wheel"
PIP_DISABLE_PIP_VERSION_CHECK=1 "$work/fresh/bin/python" -m pip check
cd "$work"  # outside the source tree: the data comes from the package
shape=$("$work/fresh/bin/python" -c "import wpg; print(wpg.plan(wpg.load_scenario('scenarios/platform_12_5cm.yaml')).arrays(0.01)['com'].shape)")
echo "com: $shape"
[ "$shape" = "(1791, 3)" ]
"$work/fresh/bin/wpg-view" --help >/dev/null 2>&1 || { echo "no wpg-view console script" >&2; exit 1; }
echo "the wheel installs and plans in a fresh environment"
