#!/usr/bin/env python3
"""wpg sim --log streams (issue 28): the log goes to LOG.partial as the run goes, so the run's peak
resident memory with --log stays within 10 % of the same run without it (before, the whole log was
held until the end: 30.4 MB against 13.9 MB on flat_10_steps; docs/results.md, "Long runs"). The log is whole: a header and one row per control step (1 kHz) with as many fields, and
nothing is left under LOG.partial. Usage: log_memory_test.py WPG ROOT."""
import os
import subprocess
import sys
import tempfile


def peak_rss_kib(args):
    """Runs args; its exit code and its peak resident set size [KiB] (wait4's ru_maxrss)."""
    child = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(child.pid, 0)
    child.returncode = os.waitstatus_to_exitcode(status)
    return child.returncode, usage.ru_maxrss


def main(wpg, root):
    scenario = os.path.join(root, "scenarios", "flat_10_steps.yaml")
    failures = 0
    with tempfile.TemporaryDirectory() as work:
        log = os.path.join(work, "log.csv")
        code, without = peak_rss_kib([wpg, "sim", scenario])
        code_log, with_log = peak_rss_kib([wpg, "sim", scenario, "--log", log])
        print("peak resident memory: %d KiB without --log, %d KiB with it" % (without, with_log))
        for name, ok in [
            ("both runs walk (exit 0)", code == 0 and code_log == 0),
            ("with --log within 10 %% of without (%.1f %%)" % (100.0 * (with_log / without - 1.0)),
             with_log <= 1.10 * without),
            ("no log.csv.partial left", not os.path.exists(log + ".partial")),
        ]:
            print(("ok   " if ok else "FAIL ") + name)
            failures += not ok
        with open(log) as f:
            header = f.readline().rstrip("\n").split(",")
            rows = [line.rstrip("\n").split(",") for line in f]
        whole = header[0] == "t[s]" and len(rows) > 10000 and all(len(r) == len(header) for r in rows)
        steps = [float(r[0]) for r in rows[:3]]
        print(("ok   " if whole else "FAIL ") + "the log: %d columns, %d whole rows" % (len(header), len(rows)))
        at_1khz = abs(steps[1] - steps[0] - 0.001) < 1e-6 and abs(steps[2] - steps[1] - 0.001) < 1e-6
        print(("ok   " if at_1khz else "FAIL ") + "a row per control step (1 ms apart)")
        failures += (not whole) + (not at_1khz)
    print("%d failure(s)" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
