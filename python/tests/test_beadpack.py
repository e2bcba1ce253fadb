# Copyright (c) 2026 the beadpack authors
# SPDX-License-Identifier: MIT
"""The Python module against the command line it shares its code with.

CTest runs this with PYTHONPATH at the module in the build tree and BEADPACK_BIN at the
beadpack binary (python/CMakeLists.txt). Every comparison with the CLI is exact: the module
runs the same compiled code, so any difference at all is a bug, not round-off.
"""
import csv
import gc
import json
import math
import os
import signal
import subprocess
import tempfile
import threading
import time
import unittest
from pathlib import Path

import numpy as np

import beadpack

SOURCE = Path(os.environ.get("BEADPACK_SOURCE_DIR", Path(__file__).resolve().parents[2]))
QUICK = SOURCE / "experiments" / "scenes" / "quick.toml"
TINY = Path(__file__).resolve().parent / "tiny.toml"  # 120 beads: the DEM takes about 2 s
BIN = os.environ.get("BEADPACK_BIN")
COUNT = 120
SEED = 3
THREADS = 2


def cli(*args, check=True):
    result = subprocess.run([BIN, *map(str, args)], capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError(f"beadpack {' '.join(map(str, args))}: {result.stderr}")
    return result


def read_csv(path):
    """packing.csv (id,species,x,y,z,r) read without beadpack: the reference for read()."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(r for r in f if not r.startswith("#")))
    positions = np.array([[float(r["x"]), float(r["y"]), float(r["z"])] for r in rows])
    return positions, np.array([float(r["r"]) for r in rows]), [r["species"] for r in rows]


def as_module_value(value):
    """A report.json value as the module gives it: numeric lists as numpy arrays, null in
    them NaN (beadpack.analyze's documented conversion)."""
    if isinstance(value, dict):
        return {k: as_module_value(v) for k, v in value.items()}
    if isinstance(value, list) and value:
        def numeric(v):
            return v is None or (isinstance(v, (int, float)) and not isinstance(v, bool))
        rows = value if isinstance(value[0], list) else None
        flat = [v for row in rows for v in row] if rows and all(
            isinstance(r, list) and len(r) == len(rows[0]) and r for r in rows) else (
            None if rows else value)
        if flat is not None and all(numeric(v) for v in flat) and any(v is not None for v in flat):
            ints = all(isinstance(v, int) for v in flat)
            return np.array([[(math.nan if v is None else v) for v in r] for r in rows]
                            if rows else [(math.nan if v is None else v) for v in value],
                            dtype=np.int64 if ints else np.float64)
        return [as_module_value(v) for v in value]
    return value


class Same(unittest.TestCase):
    def assert_same(self, got, want, where="report"):
        """Equal values, exactly: arrays by dtype, shape and bits (NaN equal to NaN)."""
        if isinstance(want, dict):
            self.assertIsInstance(got, dict, where)
            self.assertEqual(sorted(got), sorted(want), where)
            for k in want:
                self.assert_same(got[k], want[k], f"{where}.{k}")
        elif isinstance(want, np.ndarray):
            self.assertIsInstance(got, np.ndarray, where)
            self.assertEqual(got.dtype, want.dtype, where)
            self.assertTrue(np.array_equal(got, want, equal_nan=want.dtype.kind == "f"), where)
        elif isinstance(want, list):
            self.assertEqual(len(got), len(want), where)
            for i, (g, w) in enumerate(zip(got, want)):
                self.assert_same(g, w, f"{where}[{i}]")
        else:
            self.assertEqual(type(got), type(want), where)
            self.assertEqual(got, want, where)


@unittest.skipUnless(BIN, "BEADPACK_BIN is not set (CTest sets it to the beadpack binary)")
class AgainstCli(Same):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        tmp = Path(cls.tmp.name)
        cls.scene_path = TINY
        cls.scene = beadpack.Scene.from_toml(str(cls.scene_path))
        cls.runs = {}
        for method in ("dem", "deposition"):
            out = tmp / method
            cli("run", cls.scene_path, "--method", method, "--seed", SEED, "--threads", THREADS,
                "--out", out, "--quiet")
            states = []
            result = {}

            def run():
                result["run"] = beadpack.run(cls.scene, method=method, seed=SEED,
                                             threads=THREADS, progress=states.append,
                                             progress_interval=0.0)

            # The run goes in a thread while this one wakes every 10 ms: it can only when
            # the run has released the GIL.
            worker = threading.Thread(target=run)
            ticks = 0
            start = time.monotonic()
            worker.start()
            while worker.is_alive():
                time.sleep(0.01)
                ticks += 1
            worker.join()
            packing, record = result["run"]
            cls.runs[method] = (out, packing, record, states, ticks, time.monotonic() - start)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_same_seed_same_packing_as_cli(self):
        for method, (out, packing, record, *_) in self.runs.items():
            with self.subTest(method=method):
                positions, radii, species = read_csv(out / "packing.csv")
                self.assertEqual(len(packing), COUNT)
                self.assertTrue(np.array_equal(packing.positions, positions))
                self.assertTrue(np.array_equal(packing.radii, radii))
                self.assertEqual([packing.species_names[s] for s in packing.species], species)
                cli_record = json.loads((out / "run.json").read_text())
                # Everything but the clock readings is the same run.
                for key in ("method", "seed", "particles", "packing_fraction", "max_overlap_rel",
                            "particles_lost", "scene", "revision"):
                    self.assertEqual(record[key], cli_record[key], key)

    def test_read_equals_run(self):
        out, packing, *_ = self.runs["dem"]
        for name in ("packing.csv", "packing.dump"):
            with self.subTest(file=name):
                read = beadpack.read(str(out / name), scene=self.scene)
                self.assertTrue(np.array_equal(read.positions, packing.positions))
                self.assertTrue(np.array_equal(read.radii, packing.radii))
                self.assertTrue(np.array_equal(read.species, packing.species))
                self.assertTrue(np.array_equal(read.ids, packing.ids))
                self.assertEqual(read.species_names, packing.species_names)
                self.assertEqual(read.container, packing.container)
        # Without a scene a dump's species are its types and the vessel is not known yet.
        bare = beadpack.read(str(out / "packing.dump"))
        self.assertEqual(bare.species_names, ["1", "2"])
        self.assertTrue(np.array_equal(bare.species, packing.species))
        self.assertIsNone(bare.container)

    def test_analyze_equals_cli_report(self):
        out, packing, *_ = self.runs["dem"]
        report_path = out / "analyze.json"
        cli("analyze", out / "packing.csv", "--scene", self.scene_path, "--out", report_path)
        want = as_module_value(json.loads(report_path.read_text()))
        self.assertIn("packing_fraction", want)
        got = beadpack.analyze(beadpack.read(str(out / "packing.csv"), scene=self.scene),
                               scene=self.scene)
        self.assert_same(got, want)
        # The run's own packing (its vessel known) gives the same report but for the file name.
        from_run = beadpack.analyze(packing, scene=self.scene)
        del want["input"]
        self.assert_same(from_run, want)
        # A profile or histogram is a numpy array.
        self.assertIsInstance(got["coordination"]["all"]["histogram"], np.ndarray)

    def test_analyze_with_container_and_gap_equals_cli(self):
        out, *_ = self.runs["deposition"]
        dump = out / "packing.dump"
        report_path = out / "analyze-container.json"
        cli("analyze", dump, "--container", "cylinder:0.01,0.04", "--gap", "3e-5", "--out",
            report_path)
        want = as_module_value(json.loads(report_path.read_text()))
        got = beadpack.analyze(beadpack.read(str(dump)), container="cylinder:0.01,0.04",
                               gap=3e-5)
        self.assert_same(got, want)

    def test_bad_input_raises_the_cli_message(self):
        scene = beadpack.Scene.from_toml(str(self.scene_path))
        with self.assertRaises(beadpack.SceneError) as caught:
            scene.set("material.friction", -1)
        self.assertIsInstance(caught.exception, beadpack.InputError)
        self.assertIsInstance(caught.exception, ValueError)
        self.assertIn("material.friction", str(caught.exception))
        result = cli("run", self.scene_path, "--set", "material.friction=-1", check=False)
        self.assertEqual(result.returncode, 2)
        self.assertEqual(result.stderr.strip(), f"beadpack: error: {caught.exception}")
        # The failed set changed nothing.
        self.assertEqual(scene.overrides, [])
        self.assertEqual(scene.to_toml(), self.scene.to_toml())
        scene.set("material.friction", 0.4)
        self.assertEqual(scene.overrides, ["material.friction=0.4"])
        self.assertEqual(scene.to_dict()["material"]["friction"], 0.4)

    def test_start_and_out_are_the_clis_from_and_out(self):
        # ls grown from the deposition packing: `run --from FILE --out DIR` against
        # run(start=FILE, out=DIR) and run(start=Packing): the same code, so the same bytes.
        dep_out, *_ = self.runs["deposition"]
        start_file = dep_out / "packing.csv"
        tmp = Path(self.tmp.name)
        cli("run", self.scene_path, "--method", "ls", "--seed", SEED, "--threads", THREADS,
            "--from", start_file, "--out", tmp / "ls-cli", "--quiet")
        packing, record = beadpack.run(self.scene, method="ls", seed=SEED, threads=THREADS,
                                       start=start_file, out=tmp / "ls-py")
        for name in ("packing.csv", "packing.dump", "report.json"):
            with self.subTest(file=name):
                self.assertEqual((tmp / "ls-py" / name).read_bytes(),
                                 (tmp / "ls-cli" / name).read_bytes())
        self.assertEqual(json.loads((tmp / "ls-py" / "run.json").read_text())["scene"],
                         record["scene"])
        positions, *_ = read_csv(tmp / "ls-cli" / "packing.csv")
        self.assertTrue(np.array_equal(packing.positions, positions))
        # A Packing read with the scene is the same start as its file.
        from_packing, _ = beadpack.run(self.scene, method="ls", seed=SEED, threads=THREADS,
                                       start=beadpack.read(str(start_file), scene=self.scene))
        self.assertTrue(np.array_equal(from_packing.positions, positions))
        # The start moved: ls grew the spheres from the deposition's positions, not at random
        # (a fresh ls run of the same seed is another packing).
        fresh, _ = beadpack.run(self.scene, method="ls", seed=SEED, threads=THREADS)
        self.assertFalse(np.array_equal(fresh.positions, positions))

    def test_start_is_refused_where_the_cli_refuses_from(self):
        dep_out, *_ = self.runs["deposition"]
        with self.assertRaises(beadpack.InputError) as caught:
            beadpack.run(self.scene, method="dem", start=dep_out / "packing.csv")
        self.assertIn("start=", str(caught.exception))
        self.assertIn("ls", str(caught.exception))
        # The count must be the scene's, as for --from.
        bigger = beadpack.Scene.from_toml(str(self.scene_path))
        bigger.set("composition.count", COUNT + 1)
        with self.assertRaises(beadpack.InputError) as caught:
            beadpack.run(bigger, method="ls", start=dep_out / "packing.csv")
        self.assertIn(f"composition.count={COUNT}", str(caught.exception))
        with self.assertRaises(beadpack.InputError) as caught:
            beadpack.run(self.scene, method="ls", start=42)
        self.assertIn("start=42", str(caught.exception))

    def test_a_run_releases_the_gil(self):
        *_, ticks, wall = self.runs["dem"]
        # Holding the GIL, the run would let this thread wake once or twice at most; released,
        # it wakes every 10 ms or so. A tenth of that leaves room for a loaded machine.
        self.assertGreater(ticks, max(3, wall / 0.01 / 10), f"{ticks} wake-ups in {wall:.2f} s")

    def test_progress_callback_is_called(self):
        for method in ("dem",):
            states = self.runs[method][3]
            self.assertGreater(len(states), 0, method)
            self.assertEqual(states[0]["unit"], "particles")
            self.assertLessEqual(states[-1]["done"], states[-1]["total"])


class WithoutCli(Same):
    def test_errors_name_the_input(self):
        scene = beadpack.Scene.from_toml(str(QUICK))
        cases = [
            (lambda: beadpack.Scene.from_toml("/nonexistent/none.toml"), beadpack.SceneError,
             "none.toml"),
            (lambda: scene.set("container.shape", "sphere"), beadpack.SceneError,
             "container.shape"),
            (lambda: scene.set("material.restitution", 1.5), beadpack.SceneError,
             "material.restitution"),
            (lambda: beadpack.run(scene, method="monte-carlo"), beadpack.InputError,
             "monte-carlo"),
            (lambda: beadpack.run(scene, seed=-1), beadpack.InputError, "seed"),
            (lambda: beadpack.read("/nonexistent/none.csv"), beadpack.InputError, "none.csv"),
        ]
        for call, error, named in cases:
            with self.subTest(named=named):
                with self.assertRaises(error) as caught:
                    call()
                self.assertIn(named, str(caught.exception))
        packing = beadpack.Packing(np.zeros((1, 3)) + 0.005, np.full(1, 0.001))
        with self.assertRaisesRegex(beadpack.InputError, "vessel"):
            beadpack.analyze(packing)
        with self.assertRaisesRegex(beadpack.InputError, "--container"):
            beadpack.analyze(packing, container="cone:1")
        with self.assertRaisesRegex(beadpack.InputError, "--gap"):
            beadpack.analyze(packing, container="box:0.01,0.01,0.01", gap=-1.0)

    def test_a_callback_error_or_ctrl_c_stops_the_run(self):
        scene = beadpack.Scene.from_toml(str(TINY))

        class Enough(Exception):
            pass

        def stop(state):
            raise Enough(state["phase"])

        with self.assertRaises(Enough):
            beadpack.run(scene, method="dem", seed=SEED, progress=stop, progress_interval=0.0)
        # SIGINT while the run holds no GIL: Python's handler runs at the next progress report
        # (every 0.25 s). It raises only while the run goes, so a signal that comes after it
        # (a fast machine) cannot hit the test runner.
        running = [True]

        def on_sigint(signum, frame):
            if running[0]:
                raise KeyboardInterrupt

        previous = signal.signal(signal.SIGINT, on_sigint)
        timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
        try:
            timer.start()
            try:
                beadpack.run(scene, method="dem", seed=SEED)
                stopped = False
            except KeyboardInterrupt:
                stopped = True
            running[0] = False
            timer.join()
        finally:
            signal.signal(signal.SIGINT, previous)
        if not stopped:
            self.skipTest("the run ended before the signal came")
        # The module still runs after an interrupted run.
        packing, _ = beadpack.run(scene, method="deposition", seed=SEED)
        self.assertEqual(len(packing), COUNT)

    def test_arrays_are_views_of_the_packing(self):
        packing, record = beadpack.run(beadpack.Scene.from_toml(str(TINY)), method="deposition",
                                       seed=1)
        self.assertEqual(record["particles"], COUNT)
        a, b = packing.positions, packing.positions
        self.assertEqual(a.shape, (COUNT, 3))
        self.assertEqual(a.strides, (24, 8))
        # Two views of the same storage, not two copies.
        self.assertTrue(np.shares_memory(a, b))
        self.assertTrue(np.shares_memory(packing.radii, packing.radii))
        self.assertIs(a.base, packing)
        self.assertFalse(a.flags.writeable)
        first = a[0].copy()
        # The view keeps the packing alive.
        del packing, b
        gc.collect()
        self.assertTrue(np.array_equal(a[0], first))

    def test_packing_from_arrays(self):
        # A simple cubic lattice of touching spheres (radius 1 mm, 5 x 5 x 5 in a 1 cm box):
        # phi global is pi/6 exactly, the box being filled to the top of its top layer; the
        # tolerance is round-off on sums of 125 volumes.
        r = 1e-3
        axis = r + 2 * r * np.arange(5)
        positions = np.array([[x, y, z] for z in axis for y in axis for x in axis])
        packing = beadpack.Packing(positions, np.full(len(positions), r))
        self.assertEqual(len(packing), 125)
        self.assertEqual(packing.species_names, ["1"])
        self.assertTrue(np.array_equal(packing.ids, np.arange(1, 126)))
        report = beadpack.analyze(packing, container="box:0.01,0.01,0.01")
        self.assertAlmostEqual(report["packing_fraction"]["global"], math.pi / 6, delta=1e-12)
        self.assertIsNone(packing.container)
        with self.assertRaisesRegex(beadpack.InputError, "radii"):
            beadpack.Packing(positions, np.full(3, r))


if __name__ == "__main__":
    unittest.main()
