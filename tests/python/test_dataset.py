"""The PyTorch Dataset: clear, adverse and paired items, crops that do not depend on the workers,
and a catalog written by rose-synth run while it reads."""

import os
import pickle
import subprocess
import unittest

import numpy as np
import torch

import rose_stereo
from rose_stereo.dataset import StereoDataset
from sample_catalog import HAS_TORCH, TOOLS, SampleCatalog


def same(one, other):
    """Equal tensors, NaN where NaN."""
    if one.is_floating_point():
        return (torch.equal(one.isnan(), other.isnan())
                and torch.equal(one.nan_to_num(), other.nan_to_num()))
    return torch.equal(one, other)


def batches(dataset, workers):
    loader = torch.utils.data.DataLoader(dataset, batch_size=2, num_workers=workers)
    return list(loader)


class DatasetTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.data = SampleCatalog()

    @classmethod
    def tearDownClass(cls):
        cls.data.close()

    def test_clear_adverse_and_paired_items(self):
        clear = StereoDataset(self.data.db, crop=(64, 32))
        self.assertEqual(len(clear), 3)
        item = clear[0]
        self.assertEqual(item["left"].shape, (3, 32, 64))
        self.assertEqual(item["left"].dtype, torch.uint8)
        self.assertEqual(item["disparity"].shape, (1, 32, 64))
        self.assertTrue(torch.equal(item["valid"], torch.isfinite(item["disparity"])))
        self.assertEqual((item["label"], item["rendition_id"]), ("clear", 0))

        self.assertEqual(len(StereoDataset(self.data.db, pairs="renditions")), 6)
        fog = StereoDataset(self.data.db, pairs="paired", crop=(64, 32), weather="fog")
        self.assertEqual(len(fog), 3)
        rendition = rose_stereo.Catalog(self.data.db).renditions(weather="fog")[0]
        item = fog[0]
        self.assertEqual(item["rendition_id"], rendition.id)
        # One window for every image of the item: the clear pair's crop is the sample's pixels
        # there, the adverse pair's the rendition's.
        frame, clear_frame = rendition.load(), rendition.sample.load()
        left = item["left"].permute(1, 2, 0).numpy()
        found = [(y, x) for y in range(48 - 32 + 1) for x in range(96 - 64 + 1)
                 if np.array_equal(frame.left[y:y + 32, x:x + 64], left)]
        self.assertEqual(len(found), 1)
        y, x = found[0]
        np.testing.assert_array_equal(item["clear_left"].permute(1, 2, 0).numpy(),
                                      clear_frame.left[y:y + 32, x:x + 64])
        np.testing.assert_array_equal(item["disparity"][0].numpy(),
                                      clear_frame.disparity[y:y + 32, x:x + 64])

    def test_the_batches_do_not_depend_on_the_workers(self):
        dataset = StereoDataset(self.data.db, pairs="paired", crop=(48, 24), seed=3)
        alone, shared = batches(dataset, 0), batches(dataset, 2)
        self.assertEqual(len(alone), 3)
        for one, other in zip(alone, shared):
            for key in ("left", "right", "clear_left", "disparity", "rendition_id"):
                self.assertTrue(same(one[key], other[key]), key)
        dataset.set_epoch(1)
        moved = batches(dataset, 2)
        self.assertFalse(all(torch.equal(a["left"], b["left"]) for a, b in zip(alone, moved)))
        dataset.set_epoch(0)
        self.assertTrue(all(torch.equal(a["left"], b["left"])
                            for a, b in zip(alone, batches(dataset, 2))))

    def test_it_pickles_as_what_it_was_made_from(self):
        dataset = StereoDataset(self.data.db, pairs="renditions", crop=(32, 16), weather="night")
        copy = pickle.loads(pickle.dumps(dataset))
        self.assertEqual(len(copy), len(dataset))
        self.assertTrue(torch.equal(copy[1]["left"], dataset[1]["left"]))

    def test_bad_arguments_are_refused_by_name(self):
        with self.assertRaisesRegex(rose_stereo.UsageError, "pairs"):
            StereoDataset(self.data.db, pairs="foggy")
        with self.assertRaisesRegex(rose_stereo.UsageError, "crop: 200x32 is larger than"):
            StereoDataset(self.data.db, crop=(200, 32))
        with self.assertRaisesRegex(rose_stereo.UsageError, "no such keyword"):
            StereoDataset(self.data.db, wether="fog")
        with self.assertRaises(IndexError):
            StereoDataset(self.data.db)[3]

    @unittest.skipUnless(HAS_TORCH, "a build without LibTorch")
    def test_frames_a_network_trained_on_are_refused_unless_asked(self):
        network = rose_stereo.Predictor("rose:" + self.data.pretrained(), device="cpu")
        with self.assertRaisesRegex(rose_stereo.UsageError,
                                    r"\d of the 3 pairs are of frames rose:.* was trained on"):
            StereoDataset(self.data.db, unseen_by=network)
        with self.assertRaisesRegex(rose_stereo.UsageError, r"\d of the 6 pairs"):
            StereoDataset(self.data.db, pairs="renditions", unseen_by=network)
        self.assertEqual(len(StereoDataset(self.data.db, unseen_by=network, allow_seen=True)), 3)
        other = SampleCatalog(frames=2, seed=5)  # another scene: frames it never saw
        try:
            self.assertEqual(len(StereoDataset(other.db, unseen_by=network)), 2)
        finally:
            other.close()

    def test_it_reads_a_catalog_that_rose_synth_run_writes(self):
        own = SampleCatalog(frames=3)
        try:
            writer = subprocess.Popen(
                [os.path.join(TOOLS, "rose-synth"), "run", "--quiet", "--db", own.db,
                 "--weather", "rain", "--depth", "sgbm", "--out", own.renders],
                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            reads = 0
            while writer.poll() is None or reads == 0:
                dataset = StereoDataset(own.db, pairs="renditions", crop=(32, 16))
                self.assertGreaterEqual(len(dataset), 6)
                for batch in batches(dataset, 2):
                    self.assertEqual(batch["left"].shape[1:], (3, 16, 32))
                reads += 1
            _, errors = writer.communicate()
            self.assertEqual(writer.returncode, 0, errors)
            self.assertEqual(len(StereoDataset(own.db, pairs="renditions", weather="rain")), 3)
        finally:
            own.close()


if __name__ == "__main__":
    unittest.main()
