#!/usr/bin/env python3
"""Keep a sweep's finished runs in the repository, so a study of days outlives the machine.

    run_archive.py save RUNS ARCHIVE      copy each finished run's run.json and report.json
    run_archive.py restore ARCHIVE RUNS   copy them back into a sweep's --out folder

A full DEM study takes more CPU hours than one session's machine lives (issue 15: the 50 %
bed and the 35 mm percolation beds are about an hour a run). The packings are megabytes a
run, but `beadpack sweep --resume` reuses a run from its run.json and report.json alone
(app/Batch.cpp, finished_run: same method, seed, resolved scene and build). So those two,
120–190 kB a run, are what is archived (experiments/results/, committed with git), under
the sweep's own layout point-P/METHOD/seed-K/. On the next machine, `restore` and then
`beadpack sweep SWEEP --out RUNS --resume --reuse-build REV` (REV: the archived run.json's
"revision") keeps them and packs only the rest; with runs still to pack, `--resume
--partial` writes the summaries of what is there, which sweep_plot, profile_plot and paired
read. coordination_table and percolation_threshold also read ARCHIVE itself (give them the
archive or the sweep folder it was saved from, not both: each run would count twice).

A run is finished when both files exist and parse as JSON objects (run.json is written last;
a folder still packing has neither, or only its checkpoint). Neither command replaces a
file: a slot already holding another run (another revision, seed or scene) is refused with
exit 2 before anything is copied, since silently replacing a kept result, or restoring over
a newer one, would lose a run. restore also refuses a slot that holds files but no run.json
(a run packing there, or stopped with its checkpoint): restore into a folder no sweep is
running in. Standard library only.
"""

import argparse
import json
import os
import tempfile

from sweep_runs import fail, run_dirs  # run_dirs: the sweep's point-N/METHOD/seed-N folders

# Files are written as beadpack writes its own (0666 less the umask), not mkstemp's 0600.
UMASK = os.umask(0)
os.umask(UMASK)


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
    for rel in run_dirs(folder):
        run_dir = os.path.join(folder, rel)
        run = read_object(os.path.join(run_dir, "run.json"))
        report = read_object(os.path.join(run_dir, "report.json"))
        # A sweep redoing this run replaces report.json and then run.json: read run.json
        # again, so the pair is one run's (a run caught mid-replace is left for next time).
        if run is None or report is None or read_object(os.path.join(run_dir, "run.json")) != run:
            continue
        runs[rel] = {"run.json": run, "report.json": report}
    return runs


def write_new(path, data):
    """Write a file that must not exist yet: through a temporary file and a hard link, so a
    stopped copy leaves no half a file and a file that appeared meanwhile is never replaced."""
    folder = os.path.dirname(path)
    os.makedirs(folder, exist_ok=True)
    handle, temp = tempfile.mkstemp(dir=folder, prefix=".run_archive-")
    try:
        os.fchmod(handle, 0o666 & ~UMASK)
        with os.fdopen(handle, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.link(temp, path)  # FileExistsError, never a replacement
    finally:
        os.unlink(temp)


def copy_runs(source, target, verb):
    if not os.path.isdir(source):
        what = "the sweep's --out folder" if verb == "save" else "the archive"
        fail(f"{source}: no such folder ({what} to read)")
    if os.path.exists(target) and not os.path.isdir(target):
        fail(f"{target}: not a folder")
    try:
        runs = finished(source)
    except OSError as error:
        fail(f"{error.filename}: {error.strerror}")
    if not runs:
        fail(f"{source}: no finished run yet (a point-P/METHOD/seed-K folder with run.json and "
             "report.json); nothing to " + verb)
    # Every conflict is found before the first copy, so a refusal leaves the target as it was.
    todo, same, conflicts, busy = [], 0, [], []
    for rel, files in runs.items():
        slot = os.path.join(target, rel)
        try:
            held = os.listdir(slot) if os.path.exists(slot) else []
        except OSError as error:
            fail(f"{slot}: {error.strerror}")
        # Beside run.json's absence, only a stopped restore's own leftovers are no other run.
        others = {name for name in held if not name.startswith(".run_archive-")} - {"report.json"}
        if verb == "restore" and "run.json" not in held and others:
            busy.append(rel)
            continue
        # run.json last, as a run writes it: a stopped copy leaves at most a report.json,
        # which neither sweep --resume nor the study scripts count as a run.
        for name in ("report.json", "run.json"):
            path = os.path.join(slot, name)
            if not os.path.lexists(path):
                todo.append((path, files[name]))
                continue
            try:
                with open(path, "rb") as fh:
                    held_bytes = fh.read()
            except OSError as error:
                fail(f"{path}: {error.strerror}")
            if held_bytes == files[name]:
                same += 1
            else:
                conflicts.append(os.path.join(rel, name))
    if busy:
        fail(f"{target}: {len(busy)} run folder(s) hold a run being packed or stopped (files "
             f"but no run.json), first {busy[0]}; nothing copied (restore before the sweep "
             "starts, into a folder no sweep is running in)")
    if conflicts:
        fail(f"{target}: {len(conflicts)} file(s) differ from {source}'s (another run in that "
             f"slot), first {conflicts[0]}; nothing copied (move that run out of {target}, or "
             f"{verb} into another folder)")
    for path, data in todo:
        try:
            write_new(path, data)
        except OSError as error:
            fail(f"cannot write {path}: {error.strerror}; the runs copied before it are whole",
                 code=1)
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
