"""docs/python.md's example runs as written, over a catalog where scripts/demo puts one."""

import os
import re
import subprocess
import sys
import unittest

from sample_catalog import SampleCatalog

DOCS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "python.md")


def example():
    with open(DOCS) as file:
        text = file.read()
    section = text[text.index("## Example"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


class DocsExampleTest(unittest.TestCase):
    def test_the_example_runs_as_written(self):
        data = SampleCatalog(db=os.path.join("out", "catalog.db"))
        try:
            result = subprocess.run([sys.executable, "-c", example()], cwd=data.folder,
                                    capture_output=True, text=True, check=False)
            self.assertEqual(result.returncode, 0, result.stderr)
            # 3 clear pairs and their fog and night renditions.
            self.assertIn("scored 9 pairs, 0 failed", result.stdout)
            report = os.path.join("out", "toy-report", "report.md")
            self.assertIn(report, result.stdout.splitlines())
            with open(os.path.join(data.folder, report)) as file:
                self.assertIn("toy", file.read())
        finally:
            data.close()


if __name__ == "__main__":
    unittest.main()
