#!/usr/bin/env bash
# `wpg report` end to end on flat_10_steps: every figure exists and is a valid PNG with content,
# the HTML references only files that exist; the unannounced platform is run as `wpg sim` runs it;
# bad input (a scenario that fails to plan, a missing log, a non-empty output directory) gives a
# clear error, exit code 2 and no half-written report.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$1" "$2"

"$wpg" report "$root/scenarios/flat_10_steps.yaml" --out "$work/report" >"$work/out" 2>&1
check "report exits 0" test $? -eq 0
check "report says where it is" grep -q "report            $work/report/index.html" "$work/out"
check "no temporary directory left" test ! -e "$work/report.partial"
for figure in fig4_foot_motion fig7_torso_height fig8_paths_and_lateral_acceleration fig10_torso_error \
  fig11_kinematic_reserves; do
  png="$work/report/$figure.png"
  check "$figure.png exists" test -s "$png"
  # A valid PNG of at least 600 x 300 px whose pixels are not all alike.
  check "$figure.png is a PNG with content" "$python" -c "
import sys, matplotlib.image as m
image = m.imread(sys.argv[1])
sys.exit(0 if open(sys.argv[1], 'rb').read(8) == b'\x89PNG\r\n\x1a\n' and image.shape[0] >= 300 and
         image.shape[1] >= 600 and image[..., :3].std() > 0.05 else 1)" "$png"
done
check "the HTML references only files that exist" "$python" -c "
import os, re, sys
page = open(os.path.join(sys.argv[1], 'index.html')).read()
refs = re.findall(r'(?:src|href)=\"([^\"]+)\"', page)
missing = [r for r in refs if not os.path.isfile(os.path.join(sys.argv[1], r))]
print('references', len(refs), 'missing', missing)
sys.exit(0 if len(refs) >= 5 and not missing else 1)" "$work/report"
check "the HTML has the runtime table" grep -q "Runtime of the planner" "$work/report/index.html"
check "the data are in the report" test -s "$work/report/data/sim_quintic.csv" -a -s "$work/report/data/plan_cubic.csv"

# The report runs a scenario as `wpg sim` does: on the unannounced platform both modes stop at the
# blocked foot and walk on, with sim's verdicts.
"$wpg" report "$root/scenarios/unknown_platform.yaml" --out "$work/platform" >"$work/out" 2>&1
check "platform report exits 0" test $? -eq 0
for mode in cubic quintic; do
  "$wpg" sim "$root/scenarios/unknown_platform.yaml" --collocation "$mode" >"$work/sim_$mode" 2>&1
  verdict=$(sed -n 's/^verdict  *//p' "$work/sim_$mode")
  check "$mode: sim walks on" grep -q "walked on from" "$work/sim_$mode"
  check "$mode: the report's run is sim's" grep -qF "$mode closed loop: $verdict" <(sed 's/  */ /' "$work/out")
done

# A scenario that fails to plan: exit 2, the reason, no report.
sed 's/x: 0.45, y: 0.10/x: 1.45, y: 0.10/' "$root/scenarios/flat_10_steps.yaml" >"$work/far.yaml"
"$wpg" report "$work/far.yaml" --out "$work/bad" >"$work/out" 2>&1
check "failing plan: exit code 2" test $? -eq 2
check "failing plan: names the problem" grep -q "out of leg reach" "$work/out"
check "failing plan: no report" test ! -e "$work/bad" -a ! -e "$work/bad.partial"

# A non-empty output directory is not overwritten.
"$wpg" report "$root/scenarios/flat_10_steps.yaml" --out "$work/report" >"$work/out" 2>&1
check "existing report: exit code 2" test $? -eq 2
check "existing report: says so" grep -q "exists and is not an empty directory" "$work/out"

# A missing log: the figure maker names it and writes nothing.
mkdir -p "$work/partial/data"
cp "$work/report/data/"* "$work/partial/data/"
rm "$work/partial/data/sim_cubic.csv"
"$python" "$root/tools/report/make_report.py" "$work/partial" >"$work/out" 2>&1
check "missing log: exit code 2" test $? -eq 2
check "missing log: names the file" grep -q "sim_cubic.csv: missing" "$work/out"
check "missing log: nothing written" sh -c "! ls '$work/partial/'*.png '$work/partial/'*.html '$work/partial/'*.partial >/dev/null 2>&1"

[ "$failures" -eq 0 ]
