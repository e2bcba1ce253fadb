"""The finished runs of beadpack sweep folders, read from the run folders themselves.

A run folder DIR/point-P/METHOD/seed-K is finished when it holds run.json (written last) and
report.json, so a sweep still running (no sweep.json yet, or a --partial one) or stopped part
way is read as far as it got. Standard library only; the study scripts beside it import it.
"""
import glob
import json
import os


def finished_runs(folders):
    """(run.json, report.json) of every finished run under `folders`, in path order."""
    for folder in folders:
        for path in sorted(glob.glob(os.path.join(folder, "point-*", "*", "seed-*", "run.json"))):
            report = os.path.join(os.path.dirname(path), "report.json")
            if not os.path.exists(report):
                continue
            with open(path) as fh:
                run = json.load(fh)
            with open(report) as fh:
                yield run, json.load(fh)


def small_fraction(run):
    """The run's small-bead (species S) volume fraction, from its resolved scene."""
    return float(run["scene"]["composition"]["volume_fractions"].get("S", 0.0))
