# Shared by the CLI end-to-end tests: a scratch directory removed on exit, and check NAME
# CONDITION... which prints ok/FAIL and counts failures. Sourced with the wpg binary and the
# project root as $1 and $2.
wpg="$1"
root="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
check() {
  local name="$1"; shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; failures=$((failures + 1)); fi
}
