#!/usr/bin/python3
"""Pairs per second of rose_stereo's readers against cv2.imread + numpy of the same files.

Makes a sample catalog of KITTI-sized pairs (rose-synth sample, 1242x375, in KITTI 2015's layout),
then reads every pair, round after round, alternately through the toolkit (Sample.load(), and the
PyTorch Dataset's items) and through OpenCV's Python decoder doing the same work, the arrays
checked equal once: for a Frame, left and right as RGB and the three maps of a KITTI 2015 frame (the
16-bit disparity and noc disparity / 256 with NaN where unknown, the object map); for an item, the
images and the disparity as the Dataset's tensors. Prints each side's median pairs per second and the ratio (toolkit /
OpenCV): above 1 the toolkit is faster. Side by side in one run, since absolute times vary.

    PYTHONPATH=build/python bench/dataset_throughput.py [--frames 8] [--rounds 7] [--tools build/tools]
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import cv2
import numpy as np
import torch

import rose_stereo
from rose_stereo.dataset import StereoDataset


def opencv_disparity(path):
    raw = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    disparity = raw.astype(np.float32) / 256
    disparity[raw == 0] = np.nan
    return disparity


def opencv_images(sample):
    left = cv2.imread(str(sample.files["left"]), cv2.IMREAD_COLOR)[:, :, ::-1]
    right = cv2.imread(str(sample.files["right"]), cv2.IMREAD_COLOR)[:, :, ::-1]
    return left, right


def opencv_frame(sample):
    left, right = opencv_images(sample)
    disparity = opencv_disparity(sample.files["disparity"])
    disparity_noc = opencv_disparity(sample.files["disparity_noc"])
    object_map = cv2.imread(str(sample.files["object_map"]), cv2.IMREAD_UNCHANGED)
    return left, right, disparity, disparity_noc, object_map


def opencv_item(sample):
    left, right = opencv_images(sample)
    disparity = opencv_disparity(sample.files["disparity"])
    return {
        "left": torch.from_numpy(np.ascontiguousarray(left)).permute(2, 0, 1),
        "right": torch.from_numpy(np.ascontiguousarray(right)).permute(2, 0, 1),
        "disparity": torch.from_numpy(disparity).unsqueeze(0),
        "valid": torch.from_numpy(np.isfinite(disparity)).unsqueeze(0),
    }


def pairs_per_second(read, items):
    start = time.perf_counter()
    for item in items:
        read(item)
    return len(items) / (time.perf_counter() - start)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=8)
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--tools", default=os.path.join("build", "tools"))
    arguments = parser.parse_args()
    cv2.setNumThreads(1)  # one decode at a time on both sides
    with tempfile.TemporaryDirectory(prefix="rose-dataset-bench-") as folder:
        root, db = os.path.join(folder, "sample"), os.path.join(folder, "c.db")
        for command in (["sample", "--out", root, "--frames", str(arguments.frames)],
                        ["index", "--quiet", "--db", db, "--dataset", "kitti2015", "--root", root]):
            subprocess.run([os.path.join(arguments.tools, "rose-synth"), *command], check=True)
        samples = rose_stereo.Catalog(db).samples()
        dataset = StereoDataset(db)
        indices = list(range(len(dataset)))

        # The same arrays on both sides.
        for sample in samples:
            frame = sample.load()
            left, right, disparity, disparity_noc, object_map = opencv_frame(sample)
            assert np.array_equal(frame.left, left) and np.array_equal(frame.right, right)
            assert np.array_equal(frame.disparity, disparity, equal_nan=True)
            assert np.array_equal(frame.disparity_noc, disparity_noc, equal_nan=True)
            assert np.array_equal(frame.object_map, object_map)
            item, expected = dataset[samples.index(sample)], opencv_item(sample)
            for key, tensor in expected.items():
                assert torch.equal(item[key].nan_to_num(-1), tensor.nan_to_num(-1)), key

        rates = {"Sample.load": [], "cv2 frame": [], "StereoDataset": [], "cv2 item": []}
        for _ in range(arguments.rounds):
            rates["Sample.load"].append(pairs_per_second(lambda s: s.load(), samples))
            rates["cv2 frame"].append(pairs_per_second(opencv_frame, samples))
            rates["StereoDataset"].append(pairs_per_second(dataset.__getitem__, indices))
            rates["cv2 item"].append(pairs_per_second(opencv_item, samples))
        median = {name: statistics.median(values) for name, values in rates.items()}
        width, height = samples[0].width, samples[0].height
        print(f"{len(samples)} pairs at {width}x{height}, {arguments.rounds} rounds, median:")
        for name, value in median.items():
            print(f"  {name:14s} {value:7.1f} pairs/s")
        print(f"frames: rose_stereo / cv2 = {median['Sample.load'] / median['cv2 frame']:.2f}")
        print(f"items:  rose_stereo / cv2 = {median['StereoDataset'] / median['cv2 item']:.2f}")


if __name__ == "__main__":
    sys.exit(main())
