# Shared by the CLI end-to-end tests: a scratch directory removed on exit, and check NAME
# CONDITION... which prints ok/FAIL and counts failures. Sourced with the wpg binary and the
# project root as $1 and $2; $python is the Python with matplotlib.
wpg="$1"
root="$2"
# The Python with the project's PyPI packages (matplotlib, numpy): WPG_PYTHON, else the venv
# (WPG_VENV or .venv, as tools/setup makes it).
python="${WPG_PYTHON:-${WPG_VENV:-$root/.venv}/bin/python}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
# bad_input NAME TEXT OUTPUT COMMAND...: COMMAND exits 2, says TEXT and writes nothing at OUTPUT*.
bad_input() {
  local name="$1" text="$2" output="$3"; shift 3
  "$@" >"$work/out" 2>&1
  local rc=$?
  check "$name: exit code 2 (got $rc)" test $rc -eq 2
  [ $rc -eq 2 ] || sed 's/^/     | /' "$work/out"  # what it printed, for the failure's cause
  check "$name: message names the problem" grep -qF -- "$text" "$work/out"
  check "$name: nothing written" sh -c "! ls -d '$output'* >/dev/null 2>&1"
}
# The MuJoCo version pinned in tools/python-requirements.txt (empty where that file is not, as for
# an installed wpg's data).
mujoco_pinned=$(sed -n 's/^mujoco==//p' "$root/tools/python-requirements.txt" 2>/dev/null || true)
# walked CODE: the exit code of a run that did not fall: 0 walked, 6 walked with violations.
walked() { test "$1" -eq 0 -o "$1" -eq 6; }
check() {
  local name="$1"; shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; failures=$((failures + 1)); fi
}

# csv_value FILE COLUMN [KEY VALUE]: the value in COLUMN (a header name) of the first row of the CSV
# FILE, or of the first row whose KEY column holds VALUE.
csv_value() {
  awk -F, -v col="$2" -v key="${3:-}" -v want="${4:-}" '
    NR == 1 { for (i = 1; i <= NF; i++) at[$i] = i; next }
    key == "" || $at[key] == want { print $at[col]; exit }' "$1"
}

# small_sweep FILE NAME: a sweep of 2 collocation modes x 2 sideways pushes (0 and 40 N), 0.8 s of
# walking each with ideal sensors (the sweep and the cluster tests).
small_sweep() {
  cat >"$1" <<YAML
format: wpg-sweep 1
name: $2
scenario: $root/sweeps/base/push_flat.yaml
sensors: ideal
until: 0.8
axes:
  - {name: mode, collocation: [cubic, quintic]}
  - {name: push_y, file: scenario, path: "disturbances.pushes[0].force[1]", values: [0, 40]}
YAML
}
