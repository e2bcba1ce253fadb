"""percolation_threshold.py's pure helpers, imported from the script (the plot itself needs
matplotlib and is not drawn here). Standard library only.
"""
import importlib.util
import os
import sys
import unittest
from pathlib import Path

SOURCE = Path(os.environ.get("BEADPACK_SOURCE_DIR", Path(__file__).resolve().parents[3]))
SCRIPT = SOURCE / "experiments" / "scripts" / "percolation_threshold.py"


def load():
    # as when run as a script: its folder (sweep_runs.py) on the path
    if str(SCRIPT.parent) not in sys.path:
        sys.path.insert(0, str(SCRIPT.parent))
    spec = importlib.util.spec_from_file_location("percolation_threshold", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class SeedsLabel(unittest.TestCase):
    def setUp(self):
        self.script = load()

    def test_equal_counts_name_the_count(self):
        pairs = [(0.5, 1), (0.5, 0), (0.55, 1), (0.55, 1)]
        self.assertEqual(self.script.seeds_label(pairs), "2 seeds")

    def test_unequal_counts_name_the_range_not_the_largest(self):
        # study 5's 35 mm DEM curve: 3 seeds at 0-50 % from small-fraction, 1 seed at 55-60 %
        pairs = [(0.5, 1)] * 3 + [(0.55, 1), (0.6, 0)]
        self.assertEqual(self.script.seeds_label(pairs), "1–3 seeds a point")

    def test_means_by_fraction_sorts_and_averages(self):
        means = self.script.means_by_fraction([(0.6, 0), (0.5, 1), (0.5, 0)])
        self.assertEqual(list(means.items()), [(0.5, 0.5), (0.6, 0.0)])


if __name__ == "__main__":
    unittest.main()
