"""A pair's pixels from Python: the files as OpenCV decodes them, shared rather than copied, and a
file changed since indexing refused by name."""

import gc
import re
import unittest

import cv2
import numpy as np

import rose_stereo
from sample_catalog import SampleCatalog, SampleCatalogTest


def rgb(path):
    return cv2.imread(str(path), cv2.IMREAD_COLOR)[:, :, ::-1]


def kitti_disparity(path):
    """A KITTI 16-bit PNG as its devkit reads it: value / 256, 0 unknown (NaN)."""
    raw = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    disparity = raw.astype(np.float32) / 256
    disparity[raw == 0] = np.nan
    return disparity


class FramesTest(SampleCatalogTest):

    def test_a_samples_arrays_are_its_files(self):
        for sample in self.catalog.samples():
            frame = sample.load()
            self.assertEqual(frame.left.dtype, np.uint8)
            self.assertEqual(frame.left.shape, (48, 96, 3))
            np.testing.assert_array_equal(frame.left, rgb(sample.files["left"]))
            np.testing.assert_array_equal(frame.right, rgb(sample.files["right"]))
            self.assertEqual(frame.disparity.dtype, np.float32)
            np.testing.assert_array_equal(frame.disparity, kitti_disparity(sample.files["disparity"]))
            if "disparity_noc" in sample.files:
                np.testing.assert_array_equal(frame.disparity_noc,
                                              kitti_disparity(sample.files["disparity_noc"]))
            self.assertEqual(frame.label, "clear")
            self.assertEqual((frame.sample_id, frame.rendition_id), (sample.id, 0))
            self.assertEqual(frame.calibration, sample.calibration)
            self.assertEqual((frame.width, frame.height), (96, 48))

    def test_a_renditions_arrays_are_its_images_with_its_samples_ground_truth(self):
        for rendition in self.catalog.renditions():
            frame = rendition.load()
            np.testing.assert_array_equal(frame.left, rgb(rendition.left))
            np.testing.assert_array_equal(frame.right, rgb(rendition.right))
            self.assertFalse(np.array_equal(frame.left, rendition.sample.load().left))
            np.testing.assert_array_equal(frame.disparity, rendition.sample.load().disparity)
            self.assertEqual(frame.label, rendition.split_label)
            self.assertEqual(frame.rendition_id, rendition.id)

    def test_the_arrays_share_the_decoded_pixels_and_outlive_their_frame(self):
        sample = self.catalog.samples()[0]
        frame = sample.load()
        left = frame.left
        self.assertFalse(left.flags.owndata)  # a view of the decoded image, not a copy
        self.assertEqual(frame.left.__array_interface__["data"][0],
                         left.__array_interface__["data"][0])
        del frame
        gc.collect()
        np.testing.assert_array_equal(left, rgb(sample.files["left"]))

    def test_without_images_only_the_ground_truth_is_read(self):
        frame = self.catalog.samples()[0].load(images=False)
        self.assertIsNone(frame.left)
        self.assertIsNone(frame.right)
        self.assertEqual(frame.disparity.shape, (48, 96))

    def test_maps_reads_only_the_maps_asked_for(self):
        sample = self.catalog.samples()[0]
        self.assertIn("object_map", sample.files)  # a KITTI 2015 frame: three maps
        every = sample.load()
        self.assertIsNotNone(every.disparity_noc)
        self.assertIsNotNone(every.object_map)
        disparity = sample.load(maps="disparity")
        np.testing.assert_array_equal(disparity.disparity, every.disparity)
        np.testing.assert_array_equal(disparity.left, every.left)
        self.assertIsNone(disparity.disparity_noc)
        self.assertIsNone(disparity.object_map)
        none = self.catalog.renditions()[0].load(maps="none")
        self.assertIsNone(none.disparity)
        np.testing.assert_array_equal(none.left, rgb(self.catalog.renditions()[0].left))
        with self.assertRaisesRegex(rose_stereo.UsageError, 'maps="noc".*"all", "disparity" or'):
            sample.load(maps="noc")

    def test_a_file_changed_since_indexing_is_refused_by_name(self):
        own = SampleCatalog(frames=1)
        try:
            sample = rose_stereo.Catalog(own.db).samples()[0]
            cv2.imwrite(str(sample.files["right"]), np.zeros((24, 48, 3), np.uint8))
            # The sample is named by its left image, with what to run.
            with self.assertRaisesRegex(rose_stereo.FileError,
                                        re.escape(str(sample.files["left"])) + ": .*changed"):
                sample.load()
        finally:
            own.close()


if __name__ == "__main__":
    unittest.main()
