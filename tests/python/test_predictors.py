"""rose-bench's predictors from Python: on numpy pairs they predict what rose-bench predict writes."""

import os
import unittest

import numpy as np

import rose_stereo
from sample_catalog import HAS_TORCH, SampleCatalogTest, tool


class PredictorsTest(SampleCatalogTest):
    frames = 2

    def written(self, spec, sample, *parameters):
        out = os.path.join(self.data.folder, f"{len(os.listdir(self.data.folder))}.npy")
        tool("rose-bench", "predict", "--predictor", spec, "--left", sample.files["left"],
             "--right", sample.files["right"], "--out", out, *parameters)
        return np.load(out)

    def test_sgbm_predicts_what_rose_bench_predict_writes(self):
        predictor = rose_stereo.Predictor("sgbm")
        self.assertEqual(predictor.id, "sgbm")
        for sample in self.catalog.samples():
            frame = sample.load()
            predicted = predictor.predict(frame.left, frame.right)
            self.assertEqual((predicted.dtype, predicted.shape), (np.float32, (48, 96)))
            np.testing.assert_array_equal(predicted, self.written("sgbm", sample))
            np.testing.assert_array_equal(predictor.predict(frame), predicted)

    @unittest.skipUnless(HAS_TORCH, "a build without LibTorch")
    def test_a_rose_checkpoint_predicts_what_rose_bench_predict_writes(self):
        spec = "rose:" + self.data.pretrained()
        predictor = rose_stereo.Predictor(spec, device="cpu", iters=2, threads=1)
        self.assertRegex(predictor.weights_hash, "^[0-9a-f]+$")
        sample = self.catalog.samples()[0]
        frame = sample.load()
        np.testing.assert_array_equal(
            predictor.predict(frame.left, frame.right),
            self.written(spec, sample, "--device", "cpu", "--param", "iters=2", "--param",
                         "threads=1"))

        # The run that made it, as the catalog logged it.
        runs = self.catalog.training_runs()
        self.assertEqual([(run.name, run.step_kind) for run in runs],
                         [("sample-pretrain", "pretrain")])
        self.assertEqual(runs[0].recipe["name"], "sample-pretrain")
        self.assertEqual(self.catalog.checkpoint_of(predictor.weights_hash), (runs[0].id, 1))
        self.assertIsNone(self.catalog.checkpoint_of("0" * 16))
        self.assertEqual([step["step"] for step in self.catalog.training_steps(runs[0].id)], [1])
        drawn = set(self.catalog.training_samples(runs[0].id))
        self.assertTrue(drawn)
        self.assertLessEqual(drawn, {s.frame_identity for s in self.catalog.samples()})
        self.assertTrue(all(predictor.saw(s) == (s.frame_identity in drawn)
                            for s in self.catalog.samples()))

    def test_what_cannot_predict_is_refused_by_what_is_wrong(self):
        with self.assertRaisesRegex(rose_stereo.UsageError, "unknown predictor 'psmnet'"):
            rose_stereo.Predictor("psmnet")
        with self.assertRaisesRegex(rose_stereo.UsageError, "blocks"):
            rose_stereo.Predictor("sgbm", blocks=3)
        with self.assertRaisesRegex(rose_stereo.FileError, "missing.ckpt"):
            rose_stereo.Predictor("rose:" + os.path.join(self.data.folder, "missing.ckpt"))
        predictor = rose_stereo.Predictor("sgbm")
        frame = self.catalog.samples()[0].load()
        with self.assertRaisesRegex(rose_stereo.UsageError, "left: an RGB image"):
            predictor.predict(frame.left[:, :, 0], frame.right)
        with self.assertRaisesRegex(rose_stereo.UsageError, "differ in size"):
            predictor.predict(frame.left, frame.right[:40])
        with self.assertRaisesRegex(rose_stereo.UsageError, "without images"):
            predictor.predict(self.catalog.samples()[0].load(images=False))


if __name__ == "__main__":
    unittest.main()
