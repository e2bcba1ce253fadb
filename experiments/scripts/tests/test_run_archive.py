"""run_archive.py against the beadpack binary: an archived sweep, restored on a "new machine"
(a fresh folder), is reused by `sweep --resume` without packing a bead, and gives the same
summaries as the sweep that made it.

CTest runs this with BEADPACK_BIN at the binary and BEADPACK_SOURCE_DIR at the checkout
(tests/CMakeLists.txt). Standard library only.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SOURCE = Path(os.environ.get("BEADPACK_SOURCE_DIR", Path(__file__).resolve().parents[3]))
BIN = os.environ.get("BEADPACK_BIN")
SCRIPT = SOURCE / "experiments" / "scripts" / "run_archive.py"
# Deposition on quick.toml: a fraction of a second a run, and two points x two seeds are
# enough for a sweep with more than one run per summary cell.
SWEEP = f"""scene = "{SOURCE / 'experiments' / 'scenes' / 'quick.toml'}"
methods = ["deposition"]
seeds = 2
metrics = ["packing_fraction.sensor", "coordination.all.mean"]
[[parameter]]
key = "deposition.trials"
values = [1, 3]
"""
RUNS = [f"point-{p}/deposition/seed-{k}" for p in (0, 1) for k in (1, 2)]


def beadpack(*args):
    return subprocess.run([BIN, *map(str, args)], capture_output=True, text=True)


def archive(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True,
                          text=True)


def tree(folder):
    """{relative path: bytes} of every file under folder."""
    out = {}
    for root, _, files in os.walk(folder):
        for name in files:
            path = Path(root) / name
            out[str(path.relative_to(folder))] = path.read_bytes()
    return out


def summaries(folder):
    """sweep.json's per-point metric summaries, times and rates removed (a repacked run's
    differ; the sweep leaves them out of its bit-for-bit promise the same way)."""
    sweep = json.loads((Path(folder) / "sweep.json").read_text())
    timing = ("wall_s", "cpu_s", "_per_s")
    cells = [{method: {k: v for k, v in cell["metrics"].items() if not k.endswith(timing)}
              for method, cell in point["methods"].items()} for point in sweep["points"]]
    assert all("packing_fraction.sensor" in c["deposition"] for c in cells), folder
    return cells


@unittest.skipIf(not BIN, "BEADPACK_BIN is not set (CTest sets it)")
class RunArchiveTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="run_archive_test-"))
        cls.sweep_file = cls.tmp / "study.toml"
        cls.sweep_file.write_text(SWEEP)
        cls.runs = cls.tmp / "runs"
        made = beadpack("sweep", cls.sweep_file, "--out", cls.runs, "--quiet")
        assert made.returncode == 0, made.stderr

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def fresh(self, name):
        path = self.tmp / name
        shutil.rmtree(path, ignore_errors=True)
        return path

    def test_save_keeps_exactly_run_and_report_of_each_finished_run(self):
        kept = self.fresh("kept")
        saved = archive("save", self.runs, kept)
        self.assertEqual(saved.returncode, 0, saved.stderr)
        files = tree(kept)
        expected = {f"{run}/{name}" for run in RUNS for name in ("run.json", "report.json")}
        # No packing, no sweep summary: only what --resume and the study scripts read.
        self.assertEqual(set(files), expected)
        for path, data in files.items():
            self.assertEqual(data, (self.runs / path).read_bytes(), path)
        again = archive("save", self.runs, kept)  # saving twice copies nothing new
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertIn("0 file(s) copied", again.stdout)
        self.assertEqual(tree(kept), files)

    def test_restored_runs_are_reused_not_packed_and_summaries_are_the_sweeps(self):
        kept = self.fresh("kept-resume")
        self.assertEqual(archive("save", self.runs, kept).returncode, 0)
        machine = self.fresh("new-machine")
        restored = archive("restore", kept, machine)
        self.assertEqual(restored.returncode, 0, restored.stderr)
        resumed = beadpack("sweep", self.sweep_file, "--out", machine, "--resume")
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        self.assertEqual(resumed.stderr.count("finished earlier, reused"), len(RUNS))
        # A packed run would have written its packing.csv: none may appear.
        self.assertFalse([p for p in tree(machine) if p.endswith("packing.csv")])
        self.assertEqual(summaries(machine), summaries(self.runs))

    def test_a_part_restored_sweep_reads_as_partial_and_packs_only_the_rest(self):
        kept = self.fresh("kept-part")
        self.assertEqual(archive("save", self.runs, kept).returncode, 0)
        shutil.rmtree(kept / RUNS[-1])  # the run a stopped machine never finished
        machine = self.fresh("part-machine")
        self.assertEqual(archive("restore", kept, machine).returncode, 0)
        partial = beadpack("sweep", self.sweep_file, "--out", machine, "--resume", "--partial")
        self.assertEqual(partial.returncode, 0, partial.stderr)
        sweep = json.loads((machine / "sweep.json").read_text())
        self.assertEqual((sweep["runs_finished"], sweep["runs_pending"]), (len(RUNS) - 1, 1))
        resumed = beadpack("sweep", self.sweep_file, "--out", machine, "--resume")
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        self.assertEqual(resumed.stderr.count("finished earlier, reused"), len(RUNS) - 1)
        self.assertEqual([p for p in tree(machine) if p.endswith("packing.csv")],
                         [f"{RUNS[-1]}/packing.csv"])
        # Deposition is deterministic per seed: the repacked run equals the original.
        self.assertEqual(summaries(machine), summaries(self.runs))

    def test_unfinished_run_folders_are_not_archived(self):
        runs = self.fresh("half-done")
        shutil.copytree(self.runs, runs)
        (runs / RUNS[0] / "run.json").unlink()  # still packing: run.json comes last
        (runs / RUNS[1] / "report.json").write_text("{ not json")  # damaged
        (runs / RUNS[2] / "report.json").write_text("[]")  # JSON, but no report
        shutil.copytree(runs / RUNS[3], runs / (RUNS[3] + ".old"))  # moved aside by hand
        kept = self.fresh("kept-half")
        saved = archive("save", runs, kept)
        self.assertEqual(saved.returncode, 0, saved.stderr)
        self.assertEqual({str(Path(p).parent) for p in tree(kept)}, {RUNS[3]})
        # Written as beadpack writes files (0666 less the umask), not owner-only.
        umask = os.umask(0)
        os.umask(umask)
        for path in tree(kept):
            self.assertEqual((kept / path).stat().st_mode & 0o777, 0o666 & ~umask, path)

    def test_another_run_in_a_slot_is_refused_and_nothing_is_copied(self):
        kept = self.fresh("kept-conflict")
        self.assertEqual(archive("save", self.runs, kept).returncode, 0)
        shutil.rmtree(kept / RUNS[0])  # would be copied, were the save not refused
        other = kept / RUNS[1] / "report.json"
        other.write_bytes(other.read_bytes().replace(b"{", b"{ ", 1))  # another run's file
        before = tree(kept)
        refused = archive("save", self.runs, kept)
        self.assertEqual(refused.returncode, 2)
        self.assertIn(f"{RUNS[1]}/report.json", refused.stderr)
        self.assertEqual(tree(kept), before)

    def test_study_scripts_read_an_archive_as_its_sweep_and_skip_moved_aside_copies(self):
        kept = self.fresh("kept-read")
        self.assertEqual(archive("save", self.runs, kept).returncode, 0)
        table = SOURCE / "experiments" / "scripts" / "coordination_table.py"
        from_sweep = subprocess.run([sys.executable, str(table), str(self.runs)],
                                    capture_output=True, text=True)
        self.assertEqual(from_sweep.returncode, 0, from_sweep.stderr)
        self.assertIn("| deposition | 4 |", from_sweep.stdout)  # both points' two seeds
        shutil.copytree(kept / RUNS[0], kept / (RUNS[0] + ".old"))  # not a fifth seed
        from_archive = subprocess.run([sys.executable, str(table), str(kept)],
                                      capture_output=True, text=True)
        self.assertEqual(from_archive.returncode, 0, from_archive.stderr)
        self.assertEqual(from_archive.stdout, from_sweep.stdout)

    def test_restore_over_another_run_json_is_refused_and_nothing_is_copied(self):
        kept = self.fresh("kept-newer")
        self.assertEqual(archive("save", self.runs, kept).returncode, 0)
        machine = self.fresh("newer-machine")
        shutil.copytree(self.runs, machine)
        shutil.rmtree(machine / RUNS[0])  # would be restored, were the restore not refused
        newer = machine / RUNS[1] / "run.json"  # a run of another build in the slot
        newer.write_bytes(newer.read_bytes().replace(b"{", b"{ ", 1))
        before = tree(machine)
        refused = archive("restore", kept, machine)
        self.assertEqual(refused.returncode, 2)
        self.assertIn(f"{RUNS[1]}/run.json", refused.stderr)
        self.assertEqual(tree(machine), before)
        saved = archive("save", machine, kept)  # and the other way round
        self.assertEqual(saved.returncode, 2)
        self.assertIn(f"{RUNS[1]}/run.json", saved.stderr)

    def test_restore_refuses_a_slot_a_run_is_packing_in_but_finishes_its_own_stopped_copy(self):
        kept = self.fresh("kept-busy")
        self.assertEqual(archive("save", self.runs, kept).returncode, 0)
        machine = self.fresh("busy-machine")
        (machine / RUNS[2]).mkdir(parents=True)
        (machine / RUNS[2] / "checkpoint.bin").write_bytes(b"a run in flight")
        refused = archive("restore", kept, machine)
        self.assertEqual(refused.returncode, 2)
        self.assertIn(RUNS[2], refused.stderr)
        self.assertEqual(set(tree(machine)), {f"{RUNS[2]}/checkpoint.bin"})
        # A restore stopped between a run's two files left only its report.json: no run yet
        # to any reader, and the next restore completes it.
        shutil.rmtree(machine)
        (machine / RUNS[2]).mkdir(parents=True)
        shutil.copy(kept / RUNS[2] / "report.json", machine / RUNS[2])
        restored = archive("restore", kept, machine)
        self.assertEqual(restored.returncode, 0, restored.stderr)
        self.assertEqual(tree(machine), tree(kept))

    def test_missing_or_empty_folders_are_exit_2_with_the_folder_named(self):
        missing = self.tmp / "no-such-folder"
        refused = archive("restore", missing, self.fresh("unused"))
        self.assertEqual(refused.returncode, 2)
        self.assertIn(str(missing), refused.stderr)
        self.assertFalse((self.tmp / "unused").exists())
        empty = self.fresh("empty")
        empty.mkdir()
        refused = archive("save", empty, self.fresh("unused"))
        self.assertEqual(refused.returncode, 2)
        self.assertIn("no finished run", refused.stderr)
        self.assertFalse((self.tmp / "unused").exists())


if __name__ == "__main__":
    unittest.main()
