#!/usr/bin/env bash
# Both headless GL backends end to end (sim/include/wpg/sim/gl_context.h): `--gl egl` and
# `--gl osmesa` each render a snapshot and say so; WPG_GL chooses when --gl is not given, and the
# default is EGL where it works; the same frame from both differs by at most 2 grey levels on
# 99.9 % of its pixels; a bad backend name or a missing backend library exits 2 with a message
# naming the backend and what to install, and writes nothing. (The libraries are hidden in a
# mount namespace, /dev/null bound over them: needs root, as the package test does.)
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
flat="$root/scenarios/flat_10_steps.yaml"
shot=(snapshot "$flat" --time 0.8 --width 640 --height 360)

for gl in egl osmesa; do
  "$wpg" "${shot[@]}" --out "$work/$gl.png" --gl "$gl" >"$work/out_$gl" 2>&1
  check "--gl $gl renders" test $? -eq 0 -a -s "$work/$gl.png"
  check "--gl $gl is printed" grep -qF "rendering         GL backend $gl (--gl)" "$work/out_$gl"
done
WPG_GL=osmesa "$wpg" "${shot[@]}" --out "$work/env.png" >"$work/out" 2>&1
check "WPG_GL=osmesa chooses OSMesa" grep -qF "GL backend osmesa (WPG_GL)" "$work/out"
env -u WPG_GL "$wpg" "${shot[@]}" --out "$work/default.png" >"$work/out" 2>&1
check "the default is EGL where it works" grep -qF "GL backend egl (default: EGL works here)" "$work/out"

# The same frame from both backends: the share of pixels whose largest channel difference exceeds
# 2 grey levels (of 255) is at most 0.1 %.
"$python" - "$work/egl.png" "$work/osmesa.png" >"$work/diff" 2>&1 <<'PY'
import sys
import matplotlib.image as image
import numpy as np
a, b = ((image.imread(p)[..., :3] * 255).round().astype(int) for p in sys.argv[1:])
d = np.abs(a - b).max(axis=2)
print(f"largest difference {d.max()} grey levels; {100 * (d > 2).mean():.4f} % of pixels differ by more than 2")
sys.exit(0 if a.shape == b.shape and (d > 2).mean() <= 0.001 else 1)
PY
check "EGL and OSMesa frames agree: $(cat "$work/diff")" test $? -eq 0

bad_input "unknown backend" "--gl: unknown GL backend 'vulkan' (expected egl or osmesa)" "$work/x.png" \
  "$wpg" "${shot[@]}" --out "$work/x.png" --gl vulkan
bad_input "unknown WPG_GL" "WPG_GL: unknown GL backend 'glx' (expected egl or osmesa)" "$work/y.png" \
  env WPG_GL=glx "$wpg" "${shot[@]}" --out "$work/y.png"

# A backend whose library is missing.
hidden() {  # hidden LIBRARY COMMAND...: COMMAND with LIBRARY (a SONAME) unloadable
  local file; file=$(readlink -f "$(ldconfig -p | awk -v l="$1" '$1 == l && /x86-64/ {print $NF; exit}')")
  shift
  unshare --mount sh -c 'mount --bind /dev/null "$0" && exec "$@"' "$file" "$@"
}
bad_input "OSMesa missing" "GL backend osmesa: cannot load libOSMesa.so.8" "$work/o.png" \
  hidden libOSMesa.so.8 "$wpg" "${shot[@]}" --out "$work/o.png" --gl osmesa
check "OSMesa missing: names the package" grep -qF "install Debian's libosmesa6" "$work/out"
bad_input "EGL missing" "GL backend egl: cannot load libEGL.so.1" "$work/e.png" \
  hidden libEGL.so.1 "$wpg" "${shot[@]}" --out "$work/e.png" --gl egl
check "EGL missing: names the packages" grep -qF "install Debian's libegl1 and libegl-mesa0" "$work/out"
# Without EGL the default falls back to OSMesa, and says why.
hidden libEGL.so.1 env -u WPG_GL "$wpg" "${shot[@]}" --out "$work/fallback.png" >"$work/out" 2>&1
check "no EGL: the default renders with OSMesa" test $? -eq 0 -a -s "$work/fallback.png"
check "no EGL: the default says why" grep -qF "GL backend osmesa (default: EGL does not work here (GL backend egl: cannot load libEGL.so.1" "$work/out"

[ "$failures" -eq 0 ]
