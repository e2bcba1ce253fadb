"""paired.py on hand-made sweep folders whose paired differences are known exactly: the
mean, sd and 95 % t interval it prints are checked against closed forms, and only the
sweep's exact run folders are paired. Standard library only.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SOURCE = Path(os.environ.get("BEADPACK_SOURCE_DIR", Path(__file__).resolve().parents[3]))
SCRIPT = SOURCE / "experiments" / "scripts" / "paired.py"


def t95(df):
    """The two-sided 95 % Student t quantile in closed form, for the degrees of freedom that
    have one (df 1: the Cauchy quantile; df 2: (2p - 1) / sqrt(2 p (1 - p)))."""
    p = 0.975
    if df == 1:
        return math.tan(math.pi * (p - 0.5))
    if df == 2:
        return (2 * p - 1) / math.sqrt(2 * p * (1 - p))
    raise ValueError(df)


def write(path, doc):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(doc))


def run_folder(sweep, point, seed, phi, cpu, name=None):
    seed_dir = sweep / f"point-{point}" / "dem" / (name or f"seed-{seed}")
    write(seed_dir / "report.json", {"packing_fraction": {"global": phi}})
    write(seed_dir / "run.json", {"cpu_s": cpu})


def paired(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True,
                          text=True)


def row(output, metric, point):
    """The printed table row for one metric and point, split into its cells."""
    for line in output.splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if cells[:2] == [metric, str(point)]:
            return cells
    raise AssertionError(f"no row for {metric} point {point} in:\n{output}")


class PairedTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.sweep = Path(self.tmp.name) / "sweep"
        write(self.sweep / "sweep.json",
              {"points": [{"index": 0}, {"index": 1}, {"index": 2}, {"index": 3}]})
        # Point 1 differs from point 0 by 0.001, 0.002, 0.003 seed by seed: mean 0.002, sd
        # exactly 0.001, whatever the base values' own scatter (0.5 to 0.7).
        for seed, (base, diff) in enumerate([(0.5, 0.001), (0.6, 0.002), (0.7, 0.003)], 1):
            run_folder(self.sweep, 0, seed, base, 100.0 * seed)
            run_folder(self.sweep, 1, seed, base + diff, 100.0 * seed + 10.0 * seed)
        # Not runs of the sweep, or not paired: copies moved aside by hand in both points
        # (the same label, so a loose glob pairs them), and a seed the base point lacks.
        # Either one counted would move the mean far from 0.002.
        run_folder(self.sweep, 0, 1, 0.0, 1.0, name="seed-1.old")
        run_folder(self.sweep, 1, 1, 9.0, 1.0, name="seed-1.old")
        run_folder(self.sweep, 1, 4, 9.0, 1.0)
        # A run stopped part way in point 1 (report.json, but not run.json, which is written
        # last) beside a finished seed 5 in point 0: not a pair.
        run_folder(self.sweep, 0, 5, 0.0, 1.0)
        run_folder(self.sweep, 1, 5, 9.0, 1.0)
        (self.sweep / "point-1" / "dem" / "seed-5" / "run.json").unlink()
        # Point 2 has two of the seeds: differences 0.01 and 0.03 (mean 0.02, sd sqrt(2)/100).
        run_folder(self.sweep, 2, 1, 0.51, 0.0)
        run_folder(self.sweep, 2, 2, 0.63, 0.0)

        # Point 3 has one seed in common with point 0: a difference of 0.05, and no spread.
        run_folder(self.sweep, 3, 3, 0.75, 0.0)

    def tearDown(self):
        self.tmp.cleanup()

    def test_three_seeds_against_closed_forms(self):
        out = paired(self.sweep, "--base", 0, "--against", 1, "--metric",
                     "packing_fraction.global")
        self.assertEqual(out.returncode, 0, out.stderr)
        cells = row(out.stdout, "packing_fraction.global", 1)
        base_mean, mean, sd, ci, rel, seeds = cells[2:]
        self.assertEqual(seeds, "3")
        self.assertEqual(base_mean, "0.6000")
        self.assertEqual(mean, "+0.0020")
        self.assertEqual(sd, "0.0010")
        half = t95(2) * 0.001 / math.sqrt(3)  # 0.002484
        self.assertEqual(ci, f"[{0.002 - half:+.4f}, {0.002 + half:+.4f}]")
        self.assertEqual(ci, "[-0.0005, +0.0045]")
        self.assertEqual(rel, f"{100 * 0.002 / 0.6:+.2f} %")

    def test_two_seeds_use_one_degree_of_freedom(self):
        out = paired(self.sweep, "--base", 0, "--against", 2, "--metric",
                     "packing_fraction.global")
        self.assertEqual(out.returncode, 0, out.stderr)
        _, _, _, mean, sd, ci, _, seeds = row(out.stdout, "packing_fraction.global", 2)
        self.assertEqual((mean, sd, seeds), ("+0.0200", "0.0141", "2"))
        half = t95(1) * math.sqrt(2) / 100 / math.sqrt(2)  # 12.706 x 0.01
        self.assertEqual(ci, f"[{0.02 - half:+.4f}, {0.02 + half:+.4f}]")

    def test_one_seed_has_no_spread(self):
        out = paired(self.sweep, "--base", 0, "--against", 3, "--metric",
                     "packing_fraction.global")
        self.assertEqual(out.returncode, 0, out.stderr)
        cells = row(out.stdout, "packing_fraction.global", 3)
        self.assertEqual(cells[2:], ["0.7000", "+0.0500", "–", "–", "+7.14 %", "1"])

    def test_run_json_metrics(self):
        # run.cpu_s reads run.json: differences 10, 20, 30 s, so mean 20 and sd 10.
        out = paired(self.sweep, "--base", 0, "--against", 1, "--metric", "run.cpu_s")
        self.assertEqual(out.returncode, 0, out.stderr)
        cells = row(out.stdout, "run.cpu_s", 1)
        self.assertEqual(cells[3:5], ["+20.0000", "10.0000"])

    def test_bad_input_exits_2_with_the_reason(self):
        cases = [
            (["--base", 7], "--base 7: the sweep has points [0, 1, 2, 3]"),
            (["--base", 0, "--against", "1,x"], "--against '1,x'"),
            (["--base", 0, "--against", "1,5"], "points [5] are not in the sweep's"),
        ]
        for extra, message in cases:
            out = paired(self.sweep, *extra, "--metric", "packing_fraction.global")
            self.assertEqual(out.returncode, 2, (extra, out.stderr))
            self.assertIn(message, out.stderr)
            self.assertEqual(out.stdout, "")
        (self.sweep / "sweep.json").unlink()
        out = paired(self.sweep, "--base", 0, "--metric", "packing_fraction.global")
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertIn("sweep.json: no such file", out.stderr)
        self.assertIn("--partial", out.stderr)
        (self.sweep / "sweep.json").write_text("{not json")
        out = paired(self.sweep, "--base", 0, "--metric", "packing_fraction.global")
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertIn("sweep.json: not a JSON file", out.stderr)


if __name__ == "__main__":
    unittest.main()
