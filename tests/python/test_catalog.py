"""A catalog from Python: what rose-synth list lists, with the same filters, and nothing written."""

import hashlib
import json
import os
import re
import unittest

import rose_stereo
from sample_catalog import SampleCatalogTest, tool


class CatalogTest(SampleCatalogTest):

    def listed(self, *arguments):
        return json.loads(tool("rose-synth", "list", "--db", self.data.db, "--json", *arguments))

    def test_samples_are_what_rose_synth_list_lists(self):
        self.assertEqual([dataset.name for dataset in self.catalog.datasets()], ["kitti2015"])
        samples = self.catalog.samples()
        self.assertEqual([sample.as_dict() for sample in samples], self.listed())
        self.assertEqual(len(samples), 3)
        sample = samples[0]
        self.assertEqual((sample.dataset, sample.split, sample.weather),
                         ("kitti2015", "training", "clear"))
        self.assertEqual((sample.width, sample.height), (96, 48))
        self.assertTrue(sample.has_ground_truth)
        self.assertTrue(os.path.isfile(sample.files["left"]))
        self.assertTrue(os.path.isfile(sample.files["disparity"]))
        self.assertGreater(sample.calibration["fx"], 0)
        self.assertRegex(sample.identity, "^[0-9a-f]{16}$")
        self.assertEqual(len({s.identity for s in samples}), 3)
        self.assertEqual(len(self.catalog.samples(dataset="kitti2015", split="training")), 3)
        self.assertEqual(self.catalog.samples(split="testing"), [])

    def test_renditions_take_every_filter_of_rose_synth_list(self):
        fog = self.catalog.renditions(weather="fog")
        self.assertEqual([r.as_dict() for r in fog],
                         self.listed("--renditions", "--weather", "fog"))
        self.assertEqual(len(fog), 3)
        sample_ids = {sample.id for sample in self.catalog.samples()}
        for rendition in fog:
            self.assertEqual((rendition.weather, rendition.status), ("fog", "done"))
            self.assertEqual(rendition.depth_source, "sgbm")
            self.assertTrue(rendition.split_label.startswith("syn-fog"), rendition.split_label)
            self.assertIn(rendition.sample.id, sample_ids)
            self.assertTrue(os.path.isfile(rendition.left))
            self.assertTrue(os.path.isfile(rendition.right))
            self.assertIsInstance(rendition.parameters, dict)
        self.assertEqual(len(self.catalog.renditions()), 6)
        self.assertEqual(len(self.catalog.renditions(status="done", depth_source="sgbm")), 6)
        self.assertEqual(self.catalog.renditions(depth_source="gt"), [])
        self.assertEqual(self.catalog.renditions(status="failed"), [])
        label = fog[0].split_label
        self.assertEqual(len(self.catalog.renditions(split_label=label)), 3)
        self.assertEqual(len(self.catalog.renditions(weather="fog", severity=fog[0].severity)), 3)
        scored = [r for r in self.catalog.renditions() if r.consistency is not None]
        if scored:
            least = min(r.consistency for r in scored)
            kept = self.catalog.renditions(max_inconsistency=least)
            self.assertTrue(all(r.consistency is None or r.consistency <= least for r in kept))
            self.assertEqual(
                [r.id for r in kept],
                [r["id"] for r in self.listed("--renditions", "--max-inconsistency", repr(least))])

    def test_a_filter_is_checked_as_on_the_command_line(self):
        with self.assertRaisesRegex(rose_stereo.UsageError, "severity"):
            self.catalog.renditions(severity=9)
        with self.assertRaisesRegex(rose_stereo.UsageError, "weathr: no such keyword.*weather"):
            self.catalog.samples(weathr="fog")
        with self.assertRaisesRegex(rose_stereo.UsageError, "severity selects renditions"):
            self.catalog.samples(severity=3)
        with self.assertRaisesRegex(rose_stereo.UsageError, "status"):
            self.catalog.renditions(status="finished")
        with self.assertRaises(ValueError):  # a UsageError is a ValueError
            self.catalog.renditions(weather=object())

    def test_a_file_that_is_no_catalog_is_refused_by_name(self):
        missing = os.path.join(self.data.folder, "none.db")
        with self.assertRaisesRegex(rose_stereo.FileError, re.escape(missing)):
            rose_stereo.Catalog(missing)
        self.assertFalse(os.path.exists(missing))
        text = os.path.join(self.data.folder, "notes.db")
        with open(text, "w") as file:
            file.write("not a database, but long enough to be read as one's header" * 20)
        with self.assertRaisesRegex(rose_stereo.FileError, re.escape(text)):
            rose_stereo.Catalog(text)

    def test_reading_writes_nothing(self):
        def state():
            with open(self.data.db, "rb") as file:
                return hashlib.sha256(file.read()).hexdigest(), os.stat(self.data.db).st_mtime_ns

        before = state()
        catalog = rose_stereo.Catalog(self.data.db)
        catalog.samples()
        catalog.renditions(weather="night")
        del catalog
        self.assertEqual(state(), before)


if __name__ == "__main__":
    unittest.main()
