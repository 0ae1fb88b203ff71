"""A user's model as a benchmark's predictor: scored into the catalog as rose-bench run scores
dir: over the same maps, item for item, resumable, recorded, and in the report."""

import os
import unittest

import numpy as np

import rose_stereo
from sample_catalog import SampleCatalogTest

SCOPES = ("filled", "est")
REGIONS = ("all", "noc", "occ", "fg", "bg", "noc-fg", "noc-bg")


class BenchmarksTest(SampleCatalogTest):
    frames = 2

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.sgbm = rose_stereo.Predictor("sgbm")

    def pairs(self):
        return self.catalog.samples() + self.catalog.renditions()

    def test_a_callable_scores_as_dir_scores_its_maps_item_for_item(self):
        maps = os.path.join(self.data.folder, "maps")
        for item in self.pairs():
            frame = item.load()
            path = os.path.join(maps, os.path.splitext(frame.image_path)[0] + ".npy")
            os.makedirs(os.path.dirname(path), exist_ok=True)
            np.save(path, self.sgbm.predict(frame))

        def model(left, right):
            return self.sgbm.predict(left, right)

        report = rose_stereo.run_benchmark(model, version="1", db=self.data.db, name="python",
                                           quiet=True)
        self.assertEqual((report["done"], report["failed"]), (6, 0), report)
        rose_stereo.run_benchmark("dir:" + maps, db=self.data.db, name="dir", quiet=True)
        catalog = rose_stereo.Catalog(self.data.db)
        python, by_dir = catalog.benchmark_items("python"), catalog.benchmark_items("dir")
        self.assertEqual(len(python), 6)
        for one, other in zip(python, by_dir):
            self.assertEqual((one.sample_id, one.rendition_id, one.split_label, one.status),
                             (other.sample_id, other.rendition_id, other.split_label, other.status))
            for scope in SCOPES:
                for region in REGIONS:
                    self.assertEqual(one.score.counts(scope, region),
                                     other.score.counts(scope, region), (scope, region))
            self.assertEqual(one.score.as_dict(), other.score.as_dict())
        recorded = {benchmark.name: benchmark for benchmark in catalog.benchmarks()}
        self.assertEqual(recorded["python"].predictor_version, "1")
        self.assertTrue(recorded["python"].predictor.startswith("python:"),
                        recorded["python"].predictor)
        self.assertIn("model", recorded["python"].predictor)

        # Rerunning resumes; another version is refused unless forced, as rose-bench run's are.
        again = rose_stereo.run_benchmark(model, version="1", db=self.data.db, name="python",
                                          quiet=True)
        self.assertEqual((again["done"], again["already_done"]), (0, 6), again)
        with self.assertRaisesRegex(rose_stereo.UsageError, "python"):
            rose_stereo.run_benchmark(model, version="2", db=self.data.db, name="python",
                                      quiet=True)
        forced = rose_stereo.run_benchmark(model, version="2", db=self.data.db, name="python",
                                           quiet=True, force=True)
        self.assertEqual(forced["done"], 6)

        files = rose_stereo.write_report(db=self.data.db, runs=["python", "dir"],
                                         out=os.path.join(self.data.folder, "report"),
                                         format=["md", "json"])
        self.assertTrue(all(os.path.isfile(path) for path in files), files)
        with open(next(str(path) for path in files if str(path).endswith(".md"))) as file:
            text = file.read()
        self.assertIn("python", text)
        self.assertIn("syn-fog", text)

    def test_a_failing_callable_fails_its_pairs_by_name_and_the_run_goes_on(self):
        def broken(left, right):
            raise RuntimeError("no weights loaded")

        report = rose_stereo.run_benchmark(broken, version="1", db=self.data.db, name="broken",
                                           quiet=True)
        self.assertEqual((report["done"], report["failed"]), (0, 6), report)
        self.assertIn("no weights loaded", report["failures"][0]["problem"])
        items = rose_stereo.Catalog(self.data.db).benchmark_items("broken")
        self.assertEqual({item.status for item in items}, {"failed"})
        self.assertIsNone(items[0].score)

        def small(left, right):
            return np.zeros((4, 4), np.float32)

        report = rose_stereo.run_benchmark(small, version="1", db=self.data.db, name="small",
                                           quiet=True)
        self.assertEqual(report["failed"], 6, report)

    def test_an_interrupted_run_stops_keeping_what_it_scored_and_resumes(self):
        calls = []

        def interrupted(left, right):
            calls.append(1)
            if len(calls) == 3:
                raise KeyboardInterrupt
            return self.sgbm.predict(left, right)

        with self.assertRaises(KeyboardInterrupt):
            rose_stereo.run_benchmark(interrupted, version="1", db=self.data.db, name="stopped",
                                      quiet=True)
        self.assertEqual(len(calls), 3)  # it stopped there
        resumed = rose_stereo.run_benchmark(interrupted, version="1", db=self.data.db,
                                            name="stopped", quiet=True)
        self.assertGreaterEqual(resumed["already_done"], 1, resumed)
        self.assertEqual(resumed["done"] + resumed["already_done"], 6, resumed)
        self.assertEqual(resumed["failed"], 0, resumed)

    def test_what_cannot_run_is_refused_before_anything_is_recorded(self):
        with self.assertRaisesRegex(rose_stereo.UsageError, "version"):
            rose_stereo.run_benchmark(lambda left, right: left[:, :, 0], db=self.data.db,
                                      name="unversioned")
        with self.assertRaisesRegex(rose_stereo.UsageError, "colour: no such keyword"):
            rose_stereo.run_benchmark("sgbm", db=self.data.db, name="x", colour=True)
        with self.assertRaisesRegex(rose_stereo.UsageError, "predictor: a spec"):
            rose_stereo.run_benchmark(42, db=self.data.db, name="x")
        with self.assertRaisesRegex(rose_stereo.UsageError, "no benchmark 'nothing'"):
            rose_stereo.Catalog(self.data.db).benchmark_items("nothing")
        names = {benchmark.name for benchmark in rose_stereo.Catalog(self.data.db).benchmarks()}
        self.assertNotIn("unversioned", names)
        self.assertNotIn("x", names)


if __name__ == "__main__":
    unittest.main()
