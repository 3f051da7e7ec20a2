#!/usr/bin/env bash
# `wpg check` end to end (issue 29): a line per scenario and mode and a summary; exit 0 when all
# walked, 6 when one walked with violations, 1 when one fell; the verdict of each run is the one
# `wpg sim` gives for the same scenario and mode (threads share nothing); JUnit XML with a test
# case per scenario and mode, the verdict and the metrics in a failure's message; bad input exits 2
# before any run and writes no XML.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"
flat="$root/scenarios/flat_10_steps.yaml"
# A bound no walk keeps, and a push no walk survives.
sed 's/^name: flat_10_steps/name: tight/; s/^    max_torso_error_deg: [0-9.]* /    max_torso_error_deg: 0.05 /' "$flat" >"$work/tight.yaml"
check "the tight copy: both modes' bound" test "$(grep -c '^    max_torso_error_deg: 0.05 ' "$work/tight.yaml")" -eq 2
sed 's/^name: flat_10_steps/name: pushed/' "$flat" >"$work/pushed.yaml"
printf 'disturbances:\n  pushes:\n    - {t: 2.0, duration: 0.2, body: torso, force: [0.0, 600.0, 0.0]}\n' >>"$work/pushed.yaml"

"$wpg" check "$flat" --modes quintic >"$work/walked" 2>&1
rc=$?
cat "$work/walked"
check "all walked: exit 0 (got $rc)" test $rc -eq 0
check "a line for the run" grep -q '^check  *1/1 flat_10_steps quintic: walked (' "$work/walked"
check "the summary" grep -q '^summary  *1 runs: 1 walked, 0 walked with violations, 0 fell, 0 failed' "$work/walked"

"$wpg" check "$flat" "$work/tight.yaml" --jobs 2 --junit "$work/suite.xml" >"$work/violated" 2>&1
rc=$?
cat "$work/violated"
check "violations: exit 6 (got $rc)" test $rc -eq 6
check "violations: four lines" test "$(grep -c '^check  *[1-4]/4 ' "$work/violated")" -eq 4
check "violations: the bound named" grep -q 'tight cubic: walked with violations: max_torso_error_deg .* > 0.05 by ' "$work/violated"
"$wpg" sim "$work/tight.yaml" --collocation cubic >"$work/sim" 2>&1
check "the verdict is wpg sim's" \
  test "$(sed -n 's/^verdict  *//p' "$work/sim")" = "$(sed -n 's/^check .*tight cubic: \(.*\) ([0-9.]* s)$/\1/p' "$work/violated")"
"$python" - "$work/suite.xml" <<'PY'
import sys
import xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
suite = root.find("testsuite")
assert root.tag == "testsuites" and suite.get("tests") == "4" and suite.get("failures") == "2", ET.tostring(root)
cases = {(c.get("classname"), c.get("name")): c for c in suite.findall("testcase")}
assert set(cases) == {(s, m) for s in ("flat_10_steps", "tight") for m in ("quintic", "cubic")}, cases
for mode in ("quintic", "cubic"):
    assert cases["flat_10_steps", mode].find("failure") is None
    failure = cases["tight", mode].find("failure")
    assert failure.get("type") == "violated", failure.attrib
    message = failure.get("message")
    assert message.startswith("walked with violations: max_torso_error_deg") and "max_zmp_tracking_rms_mm" in message, message
    assert float(cases["tight", mode].get("time")) > 0
print("junit ok")
PY
check "JUnit XML: a case per scenario and mode, failures with the verdict and the metrics" test $? -eq 0

"$wpg" check "$work/pushed.yaml" "$work/tight.yaml" --modes quintic --junit "$work/fell.xml" >"$work/fell" 2>&1
rc=$?
cat "$work/fell"
check "a fall: exit 1 over violations (got $rc)" test $rc -eq 1
check "a fall: the line" grep -q 'pushed quintic: fell at ' "$work/fell"
check "a fall: JUnit failure type fell" grep -q '<failure type="fell" message="fell at ' "$work/fell.xml"

bad_input "a missing scenario" "nonexistent.yaml" "$work/bad.xml" "$wpg" check "$flat" "$work/nonexistent.yaml" --junit "$work/bad.xml"
bad_input "a bad mode" "--modes" "$work/bad.xml" "$wpg" check "$flat" --modes quintic,linear --junit "$work/bad.xml"
bad_input "a JUnit path in no folder" "/nonexistent/x.xml" "/nonexistent/x.xml" "$wpg" check "$flat" --junit /nonexistent/x.xml
[ "$failures" -eq 0 ]
