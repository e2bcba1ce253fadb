"""The study scripts on bad input (a folder, sweep.json, run.json or report.json missing or
damaged, a folder with no runs, a bad option value): exit code 2, `SCRIPT.py: reason` on
stderr naming the file, key or argument, and nothing on stdout. Each script first reads the
same hand-made sweep folder undamaged (exit 0), so a case fails for its damage alone.

The scripts run in this process (runpy), not as subprocesses: an interpreter's start on a
busy machine costs more than all the cases together, and an exception other than SystemExit
(a traceback) fails the test all the same. Standard library only; the cases that draw need
matplotlib and are left out without it (the other error paths come before its import).
"""
import contextlib
import importlib.util
import io
import json
import os
import runpy
import sys
import tempfile
import unittest
from pathlib import Path
from unittest import mock

SOURCE = Path(os.environ.get("BEADPACK_SOURCE_DIR", Path(__file__).resolve().parents[3]))
SCRIPTS = SOURCE / "experiments" / "scripts"
sys.path.insert(0, str(SCRIPTS))  # the scripts import sweep_runs from beside them
MATPLOTLIB = importlib.util.find_spec("matplotlib") is not None

REV = "abc1234def56"
PHI, CN = "packing_fraction.sensor", "coordination.all.mean"
RUN = "point-0/dem/seed-1"  # the run folder the cases damage
GAPS = [k * 5.92e-6 for k in range(11)]  # report.json's coordination_vs_gap steps, r_c / 5


def summary(mean):
    return {"mean": mean, "sd": 0.01, "n": 2, "ci95": [mean - 0.02, mean + 0.02]}


def write(path, doc):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(doc if isinstance(doc, str) else json.dumps(doc))


def sweep_folder(folder):
    """A two-point (0 and 25 vol% small beads), two-seed DEM sweep that every script reads."""
    points = []
    for point, f in enumerate((0.0, 0.25)):
        for seed in (1, 2):
            run_dir = folder / f"point-{point}" / "dem" / f"seed-{seed}"
            write(run_dir / "run.json", {
                "method": "dem", "revision": REV, "seed": seed,
                "scene": {"composition": {"volume_fractions": {"L": 1 - f, "S": f}},
                          "container": {"shape": "cylinder", "diameter": 0.035, "height": 0.07},
                          "material": {"friction": 0.3}}})
            write(run_dir / "report.json", {
                "capillary_radius": 14.8e-6,
                "coordination": {"L-L": {"mean": 5.0 - 4 * f}, "L-S": {"mean": 8 * f},
                                 "all": {"mean": 6.0 + seed / 10}},
                "coordination_exact": {"all": {"mean": 5.5}},
                "coordination_vs_gap": {"gaps": GAPS, "all": {"mean": [5 + g * 1e5 for g in GAPS]}},
                "network": {"L-L": {"spans": f == 0.0, "largest_fraction": 0.9 - f}},
                "profile": {"fractional_height": [0.0, 0.5, 1.0], "phi": [0.55, 0.6, 0.62],
                            "sd_percent": 1.5 + seed / 10, "mean": 0.6},
                "packing_fraction": {"global": 0.6 + f / 10, "sensor": 0.61 + f / 10}})
        metrics = {PHI: summary(0.61 + f / 10), CN: summary(6.15), "run.cpu_s": summary(10.0),
                   "packing_fraction.global": summary(0.6 + f / 10)}
        points.append({"index": point,
                       "parameters": {"composition.count": "100",
                                      "composition.volume_fractions.S": str(f)},
                       "methods": {"dem": {"runs": 2, "metrics": metrics}}})
    write(folder / "sweep.json", {"name": "hand-made", "setting": "quick", "revision": REV,
                                  "seeds": [11, 12], "points": points})
    return folder


def put(folder, rel, text):
    """The folder with the file at `rel` replaced by `text`."""
    write(folder / rel, text)
    return folder


def edit(folder, rel, change):
    """The folder with the JSON file at `rel` passed through change(doc)."""
    doc = json.loads((folder / rel).read_text())
    change(doc)
    return put(folder, rel, json.dumps(doc))


def run(script, *args):
    """(exit code, stdout, stderr) of experiments/scripts/SCRIPT.py ARGS, in this process."""
    out, err = io.StringIO(), io.StringIO()
    argv = [str(SCRIPTS / f"{script}.py"), *map(str, args)]
    with mock.patch.object(sys, "argv", argv), contextlib.redirect_stdout(out), \
            contextlib.redirect_stderr(err):
        try:
            runpy.run_path(argv[0], run_name="__main__")
            code = 0
        except SystemExit as stop:
            code = 0 if stop.code is None else stop.code
    return code, out.getvalue(), err.getvalue()


class BadInputTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = Path(self.tmp.name)
        self.nowhere = self.root / "nowhere"

    def tearDown(self):
        self.tmp.cleanup()

    def sweep(self):
        """A fresh, valid sweep folder for one case to damage."""
        return sweep_folder(Path(tempfile.mkdtemp(dir=self.root)))

    def assertValid(self, script, *args):
        code, out, err = run(script, *args)
        self.assertEqual(code, 0, err)
        self.assertNotEqual(out, "")

    def assertBad(self, script, args, *messages):
        with self.subTest(script=script, args=args, messages=messages):
            code, out, err = run(script, *args)
            self.assertEqual(code, 2, err)
            self.assertEqual(out, "", "nothing half-written")
            self.assertTrue(err.startswith(f"{script}.py: "), err)
            for message in messages:
                self.assertIn(message, err)

    def bad_folders(self, script, *options):
        self.assertBad(script, [self.nowhere, *options], f"{self.nowhere}: no such folder")
        self.assertBad(script, [self.sweep() / "sweep.json", *options],
                       "sweep.json: not a folder")

    def bad_runs(self, script, missing_key):
        """The cases of the scripts that read run folders (not sweep.json)."""
        self.bad_folders(script)
        # No finished run: one without run.json is still packing, seed-1.old no run of it.
        empty = self.root / "empty"
        write(empty / "point-0" / "dem" / "seed-1" / "report.json", {})
        write(empty / "point-0" / "dem" / "seed-1.old" / "run.json", {})
        write(empty / "point-0" / "dem" / "seed-1.old" / "report.json", {})
        self.assertBad(script, [empty], "no finished runs", f"under {empty}")
        self.assertBad(script, [self.sweep(), self.nowhere], f"{self.nowhere}: no such folder")
        self.assertBad(script, [put(self.sweep(), f"{RUN}/run.json", "{not json")],
                       f"{RUN}/run.json: not a JSON file")
        self.assertBad(script, [put(self.sweep(), f"{RUN}/report.json", "[]")],
                       f"{RUN}/report.json: holds a JSON list")
        self.assertBad(script, [edit(self.sweep(), f"{RUN}/run.json", lambda d: d.pop("scene"))],
                       f"{RUN}/run.json: not a beadpack run.json (no key 'scene')")
        self.assertBad(script, [edit(self.sweep(), f"{RUN}/report.json",
                                     lambda d: d.pop(missing_key))],
                       f"{RUN}/report.json: not a beadpack report.json (no key '{missing_key}')")

    def bad_sweep_json(self, script, *options):
        """The cases of a folder's sweep.json."""
        self.bad_folders(script, *options)
        self.assertBad(script, [self.root, *options], "sweep.json: no such file",
                       "--resume --partial")
        self.assertBad(script, [put(self.sweep(), "sweep.json", "{"), *options],
                       "sweep.json: not a JSON file")
        self.assertBad(script, [edit(self.sweep(), "sweep.json", lambda d: d.pop("points")),
                                *options],
                       "sweep.json: not a beadpack sweep.json (no key 'points')")

    def test_coordination_table(self):
        self.assertValid("coordination_table", self.sweep(), "--gaps", "--friction")
        self.bad_runs("coordination_table", "coordination")
        self.assertBad("coordination_table", [edit(
            self.sweep(), f"{RUN}/report.json",
            lambda d: d["coordination_exact"]["all"].update(mean="six"))],
            f"{RUN}/report.json: not a beadpack report.json", "'six'")
        self.assertBad("coordination_table", [edit(
            self.sweep(), f"{RUN}/run.json",
            lambda d: d["scene"]["material"].pop("friction")), "--friction"],
            f"{RUN}/run.json: not a beadpack run.json (no key 'friction')")

    def test_percolation_threshold(self):
        self.assertValid("percolation_threshold", self.sweep())
        self.bad_runs("percolation_threshold", "network")
        box = edit(self.sweep(), f"{RUN}/run.json",
                   lambda d: d["scene"].update(container={"shape": "box", "size": [1, 1, 1]}))
        self.assertBad("percolation_threshold", [box],
                       f"{RUN}/run.json: scene.container.diameter is None", "cylinder")
        self.assertBad("percolation_threshold", [self.sweep(), "--plot", self.nowhere / "p.png"],
                       f"--plot {self.nowhere}/p.png: no such folder")

    def test_sweep_plot(self):
        good = self.sweep()
        column = ["--x", "composition.volume_fractions.S", "--y", PHI]
        self.assertValid("sweep_plot", good, good, *column, "--table", "--bars", "ci95")
        self.bad_sweep_json("sweep_plot", *column, "--table")
        damaged = edit(self.sweep(), "sweep.json",
                       lambda d: d["points"][1]["methods"]["dem"]["metrics"][PHI].update(mean="x"))
        self.assertBad("sweep_plot", [damaged, *column, "--table"],
                       "sweep.json: not a beadpack sweep.json", "'x'")
        self.assertBad("sweep_plot", [good, "--x", "diameter", "--y", PHI, "--table"],
                       f"--x diameter: {good}/sweep.json has no such parameter column; give "
                       "point or one of composition.count, composition.volume_fractions.S")
        self.assertBad("sweep_plot", [good, *column, "--series", "friction", "--table"],
                       "--series friction:", "give method or one of composition.count")
        self.assertBad("sweep_plot", [good, *column, "--paper", "0.018=0.56,0.035", "--table"],
                       "--paper 0.018=0.56,0.035: '0.035' is not X=Y, two numbers")
        self.assertBad("sweep_plot", [good, *column, "--table", "--out", good],
                       f"--out {good}: is a folder")
        self.assertBad("sweep_plot", [good, *column, "--table", "--out",
                                      good / "sweep.json" / "phi.png"],
                       f"--out {good}/sweep.json/phi.png: cannot make its folder")

    @unittest.skipUnless(MATPLOTLIB, "matplotlib is not installed")
    def test_figure_format(self):
        good = self.sweep()
        for script, args in (("sweep_plot", [good, "--x", "point", "--y", PHI, "--table"]),
                             ("percolation_threshold", [good]),
                             ("profile_plot", [good, "--table"]),
                             ("speed_error", [good, good, good, "--table"])):
            option = "--plot" if script == "percolation_threshold" else "--out"
            self.assertBad(script, [*args, option, self.root / "figure.pgn"],
                           f"{option} {self.root}/figure.pgn: matplotlib writes ", "not .pgn")

    def test_profile_plot(self):
        out = ["--out", self.root / "profile.png", "--table"]
        if MATPLOTLIB:
            self.assertValid("profile_plot", self.sweep(), *out)
        self.bad_sweep_json("profile_plot", *out)
        self.assertBad("profile_plot", [put(self.sweep(), f"{RUN}/run.json", "3"), *out],
                       f"{RUN}/run.json: holds a JSON int")
        self.assertBad("profile_plot", [edit(self.sweep(), f"{RUN}/report.json",
                                             lambda d: d.pop("profile")), *out],
                       f"{RUN}/report.json: not a beadpack report.json (no key 'profile')")
        self.assertBad("profile_plot", [edit(self.sweep(), f"{RUN}/report.json",
                                             lambda d: d["profile"].update(phi=[])), *out],
                       f"{RUN}/report.json: not a beadpack report.json (list index")
        other_build = self.sweep()
        for rel in [f"point-{p}/dem/seed-{k}/run.json" for p in (0, 1) for k in (1, 2)]:
            edit(other_build, rel, lambda d: d.update(revision="0ther"))
        self.assertBad("profile_plot", [other_build, *out],
                       "no finished runs of the sweep's build", f"under {other_build}")
        self.assertBad("profile_plot", [self.sweep(), "--out", self.nowhere / "p.png"],
                       f"--out {self.nowhere}/p.png: no such folder {self.nowhere}")

    def test_paper_table(self):
        report = self.sweep() / RUN / "report.json"
        self.assertValid("paper_table", f"mono={report}", f"again={report}")
        usage = "expected LABEL=report.json arguments"
        self.assertBad("paper_table", [], usage)
        self.assertBad("paper_table", [f"mono={report}", report], f"{report}: {usage}")
        self.assertBad("paper_table", [f"={report}"], f"={report}: {usage}")
        self.assertBad("paper_table", [f"mono={self.nowhere}"], f"{self.nowhere}: no such file")
        empty = put(self.sweep(), f"{RUN}/report.json", "") / RUN / "report.json"
        self.assertBad("paper_table", [f"mono={empty}"], f"{empty}: not a JSON file")
        no_gaps = edit(self.sweep(), f"{RUN}/report.json",
                       lambda d: d["coordination_vs_gap"].update(gaps=[])) / RUN / "report.json"
        self.assertBad("paper_table", [f"mono={report}", f"bad={no_gaps}"],
                       f"{no_gaps}: not a beadpack report.json")

    def test_speed_error(self):
        good = self.sweep()
        self.assertValid("speed_error", good, good, good, "--bed", good, "--table")
        self.assertBad("speed_error", [good, good, self.nowhere, "--table"],
                       f"{self.nowhere}: no such folder")
        self.assertBad("speed_error", [good, self.root, good, "--table"],
                       f"{self.root}/sweep.json: no such file")
        self.assertBad("speed_error", [good, good, good, "--bed", put(self.sweep(), "sweep.json",
                                                                      "{]"), "--table"],
                       "sweep.json: not a JSON file")
        no_phi = edit(self.sweep(), "sweep.json", lambda d: [
            p["methods"]["dem"]["metrics"].pop(PHI) for p in d["points"]])
        self.assertBad("speed_error", [no_phi, good, good, "--table"],
                       f"{no_phi}/sweep.json: no point has {PHI} and run.cpu_s summaries")
        no_cn = edit(self.sweep(), "sweep.json",
                     lambda d: d["points"][1]["methods"]["dem"]["metrics"].pop(CN))
        self.assertBad("speed_error", [good, no_cn, good, "--table"],
                       f"{no_cn}/sweep.json: not a beadpack sweep.json (no key '{CN}')")
        no_time = edit(self.sweep(), "sweep.json", lambda d: d["points"][1]["methods"]["dem"][
            "metrics"]["run.cpu_s"].update(mean=0.0))
        self.assertBad("speed_error", [good, good, no_time, "--table"],
                       f"{no_time}/sweep.json: not a beadpack sweep.json (run.cpu_s mean 0.0: "
                       "a CPU time is finite and > 0 s)")
        self.assertBad("speed_error", [good, good, good, "--table", "--out",
                                       self.nowhere / "speed.png"],
                       f"--out {self.nowhere}/speed.png: no such folder")


if __name__ == "__main__":
    unittest.main()
