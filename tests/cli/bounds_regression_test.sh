#!/usr/bin/env bash
# The shipped expect: bounds catch a regression (issue 29): `wpg check` of every shipped scenario in
# both modes with a degraded robot or controller. With 5 ms of actuator latency at least half of
# the scenario x mode runs fail their bounds (a bound exceeded, or a fall); with the stabiliser's gains halved
# at least one does.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
scenarios=("$root"/scenarios/*.yaml)
sed 's/^\(  actuator_ticks: *\)0/\15/' "$root/models/lola/sensors.yaml" >"$work/late.yaml"
check "the degraded sensors file has 5 ticks of actuator delay" grep -q '^  actuator_ticks: *5' "$work/late.yaml"
"$python" - "$root/models/lola/controller.yaml" "$work/soft.yaml" <<'PY'
import re, sys
gains = ("torso_tilt_gain", "torso_rate_gain", "admittance", "force_gain", "landing_gain", "zmp_gain", "com_gain")
text = open(sys.argv[1]).read()
start = text.index("\nstabilizer:")
end = re.compile(r"^\S", re.M).search(text, start + 2).start()
section = text[start:end]
for g in gains:
    section, n = re.subn(rf"^(  {g}: *)([0-9.eE+-]+)", lambda m: m.group(1) + repr(float(m.group(2)) / 2), section,
                         flags=re.M)
    assert n == 1, g
open(sys.argv[2], "w").write(text[:start] + section + text[end:])
PY
check "the degraded controller has its seven stabiliser gains halved" test $? -eq 0

# failing FILE: how many runs of a wpg check output fell or exceeded one of their expect: bounds.
failing() {
  grep -E '^check +[0-9]+/[0-9]+ ' "$1" | grep -cE ': fell at |(max|min)_[a-z_]+ [-0-9.e+]+ [<>] [-0-9.e+]+ by '
}
"$wpg" check "${scenarios[@]}" --jobs 2 --sensors "$work/late.yaml" >"$work/late" 2>&1
cat "$work/late"
total=$(grep -cE '^check +[0-9]+/[0-9]+ ' "$work/late")
check "5 ms actuator latency: all $((2 * ${#scenarios[@]})) runs" test "$total" -eq $((2 * ${#scenarios[@]}))
late=$(failing "$work/late")
check "5 ms actuator latency: at least half fail their bounds ($late of $total)" test $((2 * late)) -ge "$total"
"$wpg" check "${scenarios[@]}" --jobs 2 --controller "$work/soft.yaml" >"$work/soft" 2>&1
cat "$work/soft"
soft=$(failing "$work/soft")
check "halved stabiliser gains: at least one fails its bounds ($soft)" test "$soft" -ge 1
[ "$failures" -eq 0 ]
