"""rose-bench's metrics from Python: a numpy prediction scores as rose-bench metrics scores the
same maps written as files."""

import json
import os
import unittest

import cv2
import numpy as np

import rose_stereo
from sample_catalog import SampleCatalogTest, tool


class MetricsTest(SampleCatalogTest):
    frames = 2

    # The sample's ground truth with noise and holes, as a KITTI PNG (0: no prediction) and as
    # the map it stands for (NaN: no prediction).
    def noisy_prediction(self, sample, seed):
        raw = cv2.imread(str(sample.files["disparity"]), cv2.IMREAD_UNCHANGED).astype(np.int64)
        noise = np.random.default_rng(seed).integers(-900, 900, raw.shape)
        predicted = np.clip(raw + noise, 1, 65535).astype(np.uint16)
        predicted[::7, ::5] = 0
        path = os.path.join(self.data.folder, f"prediction-{sample.id}.png")
        cv2.imwrite(path, predicted)
        disparity = predicted.astype(np.float32) / 256
        disparity[predicted == 0] = np.nan
        return path, disparity

    def test_a_score_is_rose_bench_metrics_of_the_same_maps(self):
        for seed, sample in enumerate(self.catalog.samples()):
            path, prediction = self.noisy_prediction(sample, seed)
            for options, flags in (({}, []), ({"interpolate": False}, ["--no-interpolate"]),
                                   ({"max_disp": 20.0}, ["--max-disp", "20"])):
                expected = json.loads(tool("rose-bench", "metrics", "--gt", sample.files["disparity"],
                                           "--pred", path, "--json", *flags))
                score = rose_stereo.score(prediction, sample.load(images=False), **options)
                self.assertEqual(score.as_dict(), expected, options)

    def test_the_counts_make_the_metrics(self):
        sample = self.catalog.samples()[0]
        _, prediction = self.noisy_prediction(sample, 7)
        score = rose_stereo.score(prediction, sample.load())
        counts = score.counts()
        metrics = score.metrics()
        self.assertEqual(counts["valid"], metrics["valid"])
        self.assertAlmostEqual(metrics["epe"], counts["abs_error_sum"] / counts["valid"])
        self.assertAlmostEqual(metrics["bad3"], 100 * counts["over"][3.0] / counts["valid"])
        self.assertAlmostEqual(metrics["d1"], 100 * counts["d1"] / counts["valid"])
        self.assertEqual(score.ground_truth_pixels, counts["valid"])
        self.assertLess(score.predicted_pixels, score.ground_truth_pixels)  # the holes
        # KITTI 2015 defines the occlusion and object regions too.
        self.assertIsNotNone(score.metrics(region="noc"))
        self.assertIsNotNone(score.metrics("est", "noc-fg"))
        # Against the plain map: the same over every pixel with ground truth.
        plain = rose_stereo.score(prediction, sample.load().disparity)
        self.assertEqual(plain.metrics(), metrics)
        self.assertIsNone(plain.metrics(region="noc"))

    def test_what_cannot_be_scored_is_refused_by_what_is_wrong(self):
        frame = self.catalog.samples()[0].load()
        with self.assertRaisesRegex(rose_stereo.UsageError, "prediction"):
            rose_stereo.score(np.zeros((10, 10), np.float32), frame)
        with self.assertRaisesRegex(rose_stereo.UsageError, "3 dimensions"):
            rose_stereo.score(np.zeros((48, 96, 3), np.float32), frame)
        with self.assertRaisesRegex(rose_stereo.UsageError, "not an array"):
            rose_stereo.score("a map", frame)
        with self.assertRaisesRegex(rose_stereo.UsageError, "max_disp"):
            rose_stereo.score(frame.disparity, frame, max_disp=-1)
        with self.assertRaisesRegex(rose_stereo.UsageError, "region 'sky'"):
            rose_stereo.score(frame.disparity, frame).metrics(region="sky")
        # A whole-number map is taken as disparities in pixels.
        whole = np.nan_to_num(frame.disparity).astype(np.int32)
        self.assertIsNotNone(rose_stereo.score(whole, frame).metrics()["epe"])


if __name__ == "__main__":
    unittest.main()
