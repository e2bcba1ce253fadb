"""The finished runs of beadpack sweep folders, read from the run folders themselves, and the
bad-input handling the study scripts beside it share.

A run folder DIR/point-P/METHOD/seed-K is finished when it holds run.json (written last) and
report.json, so a sweep still running (no sweep.json yet, or a --partial one) or stopped part
way is read as far as it got. Bad input (a folder or file missing, a file that is not the JSON
beadpack writes, a bad option value) exits with code 2 and `SCRIPT: the reason` on stderr, as
everywhere in beadpack. Standard library only; the study scripts beside it import it.
"""
import contextlib
import glob
import json
import os
import re
import sys

# A sweep's run folders exactly: a copy moved aside by hand (seed-1.old) is no run of it.
RUN_DIR = re.compile(r"point-[0-9]+/[a-z]+/seed-[0-9]+")


def run_dirs(folder):
    """The sweep's run folders under `folder`, as paths relative to it, in path order."""
    found = (os.path.relpath(path, folder).replace(os.sep, "/")
             for path in glob.glob(os.path.join(folder, "point-*", "*", "seed-*")))
    return sorted(rel for rel in found
                  if RUN_DIR.fullmatch(rel) and os.path.isdir(os.path.join(folder, rel)))


def finished_run_dirs(folders):
    """The finished run folders under `folders` (paths), in path order."""
    for folder in folders:
        for rel in run_dirs(folder):
            run_dir = os.path.join(folder, rel)
            if all(os.path.exists(os.path.join(run_dir, name))
                   for name in ("run.json", "report.json")):
                yield run_dir


def small_fraction(run):
    """The run's small-bead (species S) volume fraction, from its resolved scene."""
    return float(run["scene"]["composition"]["volume_fractions"].get("S", 0.0))


def fail(message, code=2):
    """Bad input: the message on stderr, named after the script as argparse names its own
    errors, and exit code 2 (argparse's too); a failure that is not the input's, code 1."""
    print(f"{os.path.basename(sys.argv[0])}: {message}", file=sys.stderr)
    sys.exit(code)


def load_json(path):
    """The JSON object in `path`; a file missing, unreadable or holding no JSON object fails."""
    try:
        with open(path) as fh:
            doc = json.load(fh)
    except FileNotFoundError:
        fail(f"{path}: no such file")
    except (OSError, ValueError) as err:
        fail(f"{path}: not a JSON file ({err})")
    if not isinstance(doc, dict):
        fail(f"{path}: holds a JSON {type(doc).__name__}, not the object beadpack writes")
    return doc


@contextlib.contextmanager
def reading(path):
    """Reads of `path`'s document inside: a key it lacks or a value of the wrong kind fails
    naming the file (a traceback would name only the script's line)."""
    what = os.path.basename(path)
    try:
        yield
    except KeyError as err:
        fail(f"{path}: not a beadpack {what} (no key {err})")
    except (TypeError, ValueError, AttributeError, IndexError) as err:
        fail(f"{path}: not a beadpack {what} ({err})")


def need_folder(folder):
    if not os.path.isdir(folder):
        fail(f"{folder}: {'not a' if os.path.exists(folder) else 'no such'} folder")


def load_sweep(folder):
    """DIR/sweep.json, failing on a folder or sweep.json missing or damaged."""
    need_folder(folder)
    path = os.path.join(folder, "sweep.json")
    if not os.path.exists(path):
        fail(f"{path}: no such file (a sweep still running writes it with "
             f"`beadpack sweep FILE --out DIR --resume --partial`)")
    return load_json(path)


def study_runs(folders):
    """(run folder, run.json, report.json) of every finished run under `folders`, in path
    order, for a study script: a folder missing, a damaged file or no finished run fails."""
    for folder in folders:
        need_folder(folder)
    found = False
    for run_dir in finished_run_dirs(folders):
        found = True
        yield (run_dir, load_json(os.path.join(run_dir, "run.json")),
               load_json(os.path.join(run_dir, "report.json")))
    if not found:
        no_runs(folders)


def no_runs(folders, which=""):
    fail(f"no finished runs{which} (point-P/METHOD/seed-K folders holding run.json and "
         f"report.json) under {', '.join(folders)}")


def figure_path(option, path, make_folder=False):
    """Fail on a figure path matplotlib could not write, before any table is printed: a bad
    --out must leave nothing half-written. matplotlib is imported only for a named format."""
    folder = os.path.dirname(os.path.abspath(path))
    if make_folder:
        try:
            os.makedirs(folder, exist_ok=True)
        except OSError as err:
            fail(f"{option} {path}: cannot make its folder ({err})")
    if not os.path.isdir(folder):
        fail(f"{option} {path}: no such folder {folder}")
    if not os.access(folder, os.W_OK):
        fail(f"{option} {path}: folder {folder} is not writable")
    if os.path.isdir(path):
        fail(f"{option} {path}: is a folder; give a file name, e.g. figure.png")
    extension = os.path.splitext(path)[1][1:].lower()
    if extension:
        from matplotlib.backend_bases import FigureCanvasBase
        formats = FigureCanvasBase.get_supported_filetypes()
        if extension not in formats:
            fail(f"{option} {path}: matplotlib writes {', '.join(sorted(formats))}, "
                 f"not .{extension}")
