"""The finished runs of beadpack sweep folders, read from the run folders themselves.

A run folder DIR/point-P/METHOD/seed-K is finished when it holds run.json (written last) and
report.json, so a sweep still running (no sweep.json yet, or a --partial one) or stopped part
way is read as far as it got. Standard library only; the study scripts beside it import it.
"""
import glob
import json
import os
import re

# A sweep's run folders exactly: a copy moved aside by hand (seed-1.old) is no run of it.
RUN_DIR = re.compile(r"point-[0-9]+/[a-z]+/seed-[0-9]+")


def finished_runs(folders):
    """(run.json, report.json) of every finished run under `folders`, in path order."""
    for folder in folders:
        for path in sorted(glob.glob(os.path.join(folder, "point-*", "*", "seed-*", "run.json"))):
            run_dir = os.path.dirname(path)
            report = os.path.join(run_dir, "report.json")
            if not RUN_DIR.fullmatch(os.path.relpath(run_dir, folder).replace(os.sep, "/")) \
                    or not os.path.exists(report):
                continue
            with open(path) as fh:
                run = json.load(fh)
            with open(report) as fh:
                yield run, json.load(fh)


def small_fraction(run):
    """The run's small-bead (species S) volume fraction, from its resolved scene."""
    return float(run["scene"]["composition"]["volume_fractions"].get("S", 0.0))
