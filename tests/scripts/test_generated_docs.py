"""The figures and pictures the docs show are the ones their scripts write: README.md's headline
tables from results/data/report.json (scripts/results_report.py) and the module graph of
docs/architecture.md from the CMake files (scripts/module_graph.py). Each script is run on a copy
and must leave it as committed. results/README.md states the facts report.json holds, none typed in."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PY = "/usr/bin/python3"


def read(path):
    with open(path) as f:
        return f.read()


class GeneratedDocs(unittest.TestCase):
    def test_readme_tables_are_results_report_output(self):
        with tempfile.TemporaryDirectory() as tmp:
            readme = shutil.copy(os.path.join(ROOT, "README.md"), tmp)
            subprocess.run([PY, os.path.join(ROOT, "scripts", "results_report.py"), "--report",
                            os.path.join(ROOT, "results", "data"), "--readme", readme], check=True)
            self.assertEqual(read(readme), read(os.path.join(ROOT, "README.md")))

    def test_readme_tables_replace_what_stands_between_the_markers(self):
        with tempfile.TemporaryDirectory() as tmp:
            readme = os.path.join(tmp, "README.md")
            with open(readme, "w") as f:
                f.write("# T\n<!-- results:begin -->\nstale\n<!-- results:end -->\nafter\n")
            subprocess.run([PY, os.path.join(ROOT, "scripts", "results_report.py"), "--report",
                            os.path.join(ROOT, "results", "data"), "--readme", readme], check=True)
            text = read(readme)
            self.assertNotIn("stale", text)
            self.assertTrue(text.startswith("# T\n<!-- results:begin -->\n") and text.endswith("<!-- results:end -->\nafter\n"))
            self.assertIn("| detector | policy |", text)

    def test_results_readme_states_the_facts_of_report_json(self):
        with tempfile.TemporaryDirectory() as tmp:
            with open(os.path.join(ROOT, "results", "data", "report.json")) as f:
                report = json.load(f)
            report["facts"].update(flow_per_lane_vph={"none": 0, "low": 111, "medium": 222, "high": 333, "jam": 444},
                                   incident_duration_s={"min": 45, "max": 99}, seeds=[1234],
                                   deck={"length_m": 700, "breadth_m": 500, "cell_m": 90, "cols": 7, "rows": 5})
            shutil.copytree(os.path.join(ROOT, "results", "tables"), os.path.join(tmp, "report", "tables"))
            with open(os.path.join(tmp, "report", "report.json"), "w") as f:
                json.dump(report, f)
            os.makedirs(os.path.join(tmp, "runs"))
            subprocess.run([PY, os.path.join(ROOT, "scripts", "results_report.py"), "--report", os.path.join(tmp, "report"),
                            "--runs", os.path.join(tmp, "runs"), "--out", os.path.join(tmp, "out"), "--root", ROOT,
                            "--train-steps", "3072", "--train-seed", "11", "--wall-seconds", "600", "--jobs", "2",
                            "--machine", "a test machine", "--commit", "abc1234"], check=True)
            text = read(os.path.join(tmp, "out", "README.md"))
            for fact in ["deck 700 m x 500 m, surveyed in 7 x 5 cells of 90 m", "densities none / low / medium / high are SUMO "
                         "flows of 0 / 111 / 222 / 333 veh/h", "for 45-99 s", "master seed 1234", "about 10 minutes here",
                         "from commit abc1234", "10 episodes per lawnmower and ppo cell, 3 episodes per random cell"]:
                self.assertIn(fact, text)
            self.assertIn(read(os.path.join(ROOT, "results", "tables", "congestion.md")), text)
            self.assertTrue(os.path.exists(os.path.join(tmp, "out", "figures", "density_time_pauses_skips.png")))

    def test_module_graph_is_module_graph_output(self):
        with tempfile.TemporaryDirectory() as tmp:
            for folder in ["src", "apps", "python", "docs"]:
                shutil.copytree(os.path.join(ROOT, folder), os.path.join(tmp, folder),
                                ignore=lambda d, names: [n for n in names if not n.endswith((".txt", ".md")) and
                                                         not os.path.isdir(os.path.join(d, n))])
            subprocess.run([PY, os.path.join(ROOT, "scripts", "module_graph.py"), tmp], check=True)
            self.assertEqual(read(os.path.join(tmp, "docs", "architecture.md")),
                             read(os.path.join(ROOT, "docs", "architecture.md")))


if __name__ == "__main__":
    unittest.main()
