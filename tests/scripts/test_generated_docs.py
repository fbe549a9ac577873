"""The figures and pictures the docs show are the ones their scripts write: README.md's headline
tables from results/data/report.json (scripts/results_report.py) and the module graph of
docs/architecture.md from the CMake files (scripts/module_graph.py). Each script is run on a copy
and must leave it as committed."""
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
