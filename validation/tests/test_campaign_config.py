#!/usr/bin/python3
# Test of validation/campaign's queue (ctest validation_campaign_config): an entry's own end_time.
"""    validation/tests/test_campaign_config.py --out DIR

With a temporary campaign.toml (the real sweep file, runs and work directories under DIR), runs
nothing (--list): (a) a run whose committed summary.json reached the campaign's end time is done;
(b) the same run in an entry with a later end_time is not done, and resumable from its local
checkpoint, listed to the new end time; (c) an entry's end_time before the campaign's, and a run
listed twice, are refused with one error line. Prints "test_campaign_config.py: OK" at the end.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
VALIDATION = os.path.dirname(HERE)
CAMPAIGN = os.path.join(VALIDATION, "campaign")
SWEEP = os.path.join(VALIDATION, "sweeps", "wet_beta_cd.toml")
RUN = "liquid.beta=0.058_liquid.distribution_coefficient=0.5"
NAME = "wet_beta_cd/" + RUN


def fail(msg):
    print("test_campaign_config.py: FAILED: " + msg, file=sys.stderr)
    sys.exit(1)


def config(path, entry_end=None, twice=False):
    lines = ["end_time = 4.125", ""]
    for _ in range(2 if twice else 1):
        lines += ["[[queue]]", 'sweep = "%s"' % SWEEP, 'variants = ["%s"]' % RUN]
        if entry_end is not None:
            lines.append("end_time = %r" % entry_end)
        lines.append("")
    with open(path, "w") as f:
        f.write("\n".join(lines))


def listing(out, cfg):
    r = subprocess.run([CAMPAIGN, "--config", cfg, "--list", "--runs", os.path.join(out, "runs"),
                        "--work", os.path.join(out, "work")], capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def state_of(text):
    rows = [ln for ln in text.splitlines() if ln.startswith(NAME + " ")]
    if len(rows) != 1:
        fail("--list has no single row for %s:\n%s" % (NAME, text))
    return rows[0][len(NAME):].strip()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    out = ap.parse_args().out
    shutil.rmtree(out, ignore_errors=True)
    result = os.path.join(out, "runs", NAME)
    work = os.path.join(out, "work", NAME)
    os.makedirs(result)
    os.makedirs(work)
    with open(os.path.join(result, "summary.json"), "w") as f:
        json.dump({"simulated_time": 4.125}, f)
    open(os.path.join(work, "checkpoint_0001650000.h5"), "w").close()  # found by name only (--list)
    cfg = os.path.join(out, "campaign.toml")

    config(cfg)
    rc, text, err = listing(out, cfg)
    if rc or state_of(text) != "done (to t = 4.125 s)":
        fail("(a) a run at the campaign's end time is not done: rc %d\n%s%s" % (rc, text, err))
    print("  (a) %s: %s" % (NAME, state_of(text)))

    config(cfg, entry_end=6.125)
    rc, text, err = listing(out, cfg)
    if rc or state_of(text) != "resumable (to t = 6.125 s)" or "1 runs, 1 to do" not in text:
        fail("(b) the run extended to 6.125 s is not to do and resumable: rc %d\n%s%s" % (rc, text, err))
    print("  (b) extended: %s" % state_of(text))

    for label, kwargs, wanted in [("an end_time before the campaign's", {"entry_end": 2.0}, "is before the campaign's"),
                                  ("a run listed twice", {"twice": True}, "lists a run twice")]:
        config(cfg, **kwargs)
        rc, text, err = listing(out, cfg)
        lines = [ln for ln in err.splitlines() if ln.strip()]
        if rc == 0 or len(lines) != 1 or wanted not in lines[0]:
            fail("(c) %s is not refused in one line: rc %d\n%s%s" % (label, rc, text, err))
        print("  (c) %s refused: %s" % (label, lines[0]))
    print("test_campaign_config.py: OK")


if __name__ == "__main__":
    main()
