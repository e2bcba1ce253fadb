#!/usr/bin/env python3
"""Keep a sweep's finished runs in the repository, so a study of days outlives the machine.

    run_archive.py save RUNS ARCHIVE      copy each finished run's run.json and report.json
    run_archive.py restore ARCHIVE RUNS   copy them back into a sweep's --out folder

A full DEM study takes more CPU hours than one session's machine lives (issue 15: the 50 %
bed and the 35 mm percolation beds are about an hour a run). The packings are megabytes a
run, but `beadpack sweep --resume` reuses a run from its run.json and report.json alone
(app/Batch.cpp, finished_run: same method, seed, resolved scene and build), and every study
script reads only those two files. So those two, about 125 kB a run, are what is archived
(experiments/results/), under the sweep's own layout point-P/METHOD/seed-K/. On the next
machine, `restore` and then `beadpack sweep SWEEP --out RUNS --resume --reuse-build REV`
(REV: the archived run.json's "revision") keeps them and packs only the rest, or
`--resume --partial` writes the summaries of what is there. The study scripts
(coordination_table, percolation_threshold, paired, profile_plot) also read ARCHIVE itself.

A run is finished when both files exist and parse as JSON objects (run.json is written last;
a folder still packing has neither, or only its checkpoint). Neither command overwrites a
different file: a slot already holding another run (another revision, seed or scene) is
refused with exit 2 before anything is copied, since silently replacing a kept result, or
restoring over a newer one, would lose a run. Standard library only.
"""
import argparse
import glob
import json
import os
import sys
import tempfile

RUN_FILES = ("run.json", "report.json")


def fail(message):
    print(f"run_archive: {message}", file=sys.stderr)
    sys.exit(2)


def read_object(path):
    try:
        with open(path, "rb") as fh:
            data = fh.read()
        value = json.loads(data)
    except (OSError, ValueError):
        return None
    return data if isinstance(value, dict) else None


def finished(folder):
    """{relative run folder: {file name: bytes}} of the finished runs under a sweep folder."""
    runs = {}
    for run_json in sorted(glob.glob(os.path.join(folder, "point-*", "*", "seed-*", "run.json"))):
        run_dir = os.path.dirname(run_json)
        files = {name: read_object(os.path.join(run_dir, name)) for name in RUN_FILES}
        if all(data is not None for data in files.values()):
            runs[os.path.relpath(run_dir, folder)] = files
    return runs


def write_atomic(path, data):
    """Through a temporary file and a rename, so a stopped copy leaves no half a file."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    handle, temp = tempfile.mkstemp(dir=os.path.dirname(path), prefix=".run_archive-")
    try:
        with os.fdopen(handle, "wb") as fh:
            fh.write(data)
        os.replace(temp, path)
    except BaseException:
        os.unlink(temp)
        raise


def copy_runs(source, target, verb):
    if not os.path.isdir(source):
        what = "the sweep's --out folder" if verb == "save" else "the archive"
        fail(f"{source}: no such folder ({what} to read)")
    runs = finished(source)
    if not runs:
        fail(f"{source}: no finished run (a point-P/METHOD/seed-K folder with run.json and "
             "report.json)")
    # Every conflict is found before the first copy, so a refusal leaves the target as it was.
    todo, same, conflicts = [], 0, []
    for rel, files in runs.items():
        # run.json last, as a run writes it: a stopped copy leaves at most a report.json,
        # which neither sweep --resume nor the study scripts count as a run.
        for name in reversed(RUN_FILES):
            path = os.path.join(target, rel, name)
            if not os.path.exists(path):
                todo.append((path, files[name]))
                continue
            with open(path, "rb") as fh:
                if fh.read() == files[name]:
                    same += 1
                else:
                    conflicts.append(os.path.join(rel, name))
    if conflicts:
        fail(f"{target}: {len(conflicts)} file(s) already hold another run than {source}'s, "
             f"first {conflicts[0]}; nothing copied (move the other run away, or {verb} into "
             "another folder)")
    for path, data in todo:
        write_atomic(path, data)
    print(f"run_archive {verb}: {len(runs)} finished run(s) in {source}; {len(todo)} file(s) "
          f"copied to {target}, {same} already there")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    save = sub.add_parser("save", help="a sweep's finished runs into the archive")
    save.add_argument("runs", help="the sweep's --out folder")
    save.add_argument("archive", help="the archive folder (created if missing)")
    restore = sub.add_parser("restore", help="archived runs back into a sweep's --out folder")
    restore.add_argument("archive", help="the archive folder")
    restore.add_argument("runs", help="the sweep's --out folder (created if missing)")
    args = parser.parse_args()
    if args.command == "save":
        copy_runs(args.runs, args.archive, "save")
    else:
        copy_runs(args.archive, args.runs, "restore")


if __name__ == "__main__":
    main()
