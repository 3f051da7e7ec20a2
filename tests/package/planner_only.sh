#!/usr/bin/env bash
# The planner builds with Eigen alone: configures the source tree with every optional component off
# (WPG_BUILD_SIM, _RENDER, _CLI, _TESTS, _BENCHMARKS), installs it, and builds and runs a consumer of
# find_package(wpg COMPONENTS planner), all in a mount namespace where MuJoCo (the virtual
# environment), yaml-cpp, CLI11, GoogleTest, Google Benchmark, the GL and stb headers are hidden
# under empty folders, so that any use of them fails.
# Usage: planner_only.sh SOURCE_DIR WORK_DIR VENV_DIR
set -euo pipefail
source_dir=$1 work=$2 venv=$3
if [ "${WPG_PLANNER_ONLY_HIDDEN:-}" != 1 ]; then
  export WPG_PLANNER_ONLY_HIDDEN=1
  exec unshare --mount bash "$0" "$@"
fi
lib=/usr/lib/x86_64-linux-gnu
for hidden in "$venv" /usr/include/yaml-cpp "$lib/cmake/yaml-cpp" /usr/share/cmake/yaml-cpp /usr/include/CLI \
  /usr/include/gtest /usr/include/gmock "$lib/cmake/GTest" /usr/include/benchmark "$lib/cmake/benchmark" \
  /usr/include/GL /usr/include/EGL /usr/include/stb; do
  if [ -d "$hidden" ]; then mount -t tmpfs none "$hidden"; fi
done
rm -rf "$work"
cmake=/usr/bin/cmake
"$cmake" -S "$source_dir" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DWPG_WERROR=ON -DWPG_BUILD_SIM=OFF \
  -DWPG_BUILD_RENDER=OFF -DWPG_BUILD_CLI=OFF -DWPG_BUILD_TESTS=OFF -DWPG_BUILD_BENCHMARKS=OFF
"$cmake" --build "$work/build" --parallel "$(nproc)"
"$cmake" --install "$work/build" --prefix "$work/prefix"
if ls "$work/prefix/lib" | grep -q mujoco; then echo "planner-only install holds MuJoCo" >&2; exit 1; fi
"$cmake" -S "$source_dir/tests/package/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DPLANNER_ONLY=ON -DCMAKE_BUILD_TYPE=Release
"$cmake" --build "$work/consumer"
"$work/consumer/wpg_consumer"
echo "planner-only build and consumer: done with Eigen alone"
