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


def run_dirs(folder):
    """The sweep's run folders under `folder`, as paths relative to it, in path order."""
    found = (os.path.relpath(path, folder).replace(os.sep, "/")
             for path in glob.glob(os.path.join(folder, "point-*", "*", "seed-*")))
    return sorted(rel for rel in found
                  if RUN_DIR.fullmatch(rel) and os.path.isdir(os.path.join(folder, rel)))


def finished_runs(folders):
    """(run.json, report.json) of every finished run under `folders`, in path order."""
    for folder in folders:
        for rel in run_dirs(folder):
            run_path = os.path.join(folder, rel, "run.json")
            report_path = os.path.join(folder, rel, "report.json")
            if not (os.path.exists(run_path) and os.path.exists(report_path)):
                continue
            with open(run_path) as fh:
                run = json.load(fh)
            with open(report_path) as fh:
                yield run, json.load(fh)


def small_fraction(run):
    """The run's small-bead (species S) volume fraction, from its resolved scene."""
    return float(run["scene"]["composition"]["volume_fractions"].get("S", 0.0))
