"""A catalog's stereo pairs as a PyTorch Dataset, on top of the extension's readers.

The pairs are listed once, when the Dataset is made, through a connection that is closed right
after: what a DataLoader's workers inherit (fork) or receive (spawn: the catalog's path and the
filters, listed again there) holds no SQLite connection, and each worker decodes on its own with
the GIL released. Crops are drawn from (seed, epoch, index) alone, so the batches do not depend on
the number of workers or on which worker loads which pair.
"""

import numpy as np
import torch

from ._native import Catalog, UsageError

PAIRS = ("clear", "renditions", "paired")


class StereoDataset(torch.utils.data.Dataset):
    """Stereo pairs of a catalog for training or evaluation.

    pairs: "clear" (each sample's own images), "renditions" (each adverse rendition, with its
    sample's ground truth) or "paired" (each rendition with its sample's clear pair: what RoSe's
    step 1 and step 2 consume).
    crop: (width, height) of a random crop, the same window for every image of an item; None for
    whole frames. ground_truth: keep only samples with a disparity map, and return it.
    filters: those of Catalog.samples() ("clear") or Catalog.renditions(), e.g. weather="fog".
    unseen_by: a rose_stereo.Predictor whose weights must not have trained on the pairs (the
    network to be scored on them): a pair it saw is refused, as rose-bench refuses it, unless
    allow_seen.

    An item is a dict: "left", "right" (uint8 tensors 3 x H x W, RGB; for "paired" also
    "clear_left", "clear_right"), "disparity" (float32 1 x H x W, NaN where unknown) and "valid"
    (bool 1 x H x W) with ground_truth, and "sample_id", "rendition_id", "label".
    """

    def __init__(self, catalog, pairs="clear", crop=None, ground_truth=True, seed=0,
                 unseen_by=None, allow_seen=False, **filters):
        if pairs not in PAIRS:
            raise UsageError(f"pairs: '{pairs}' is not one of {', '.join(PAIRS)}")
        if crop is not None:
            crop = tuple(int(side) for side in crop)
            if len(crop) != 2 or min(crop) < 1:
                raise UsageError(f"crop: {crop} is not (width, height) of positive sides")
        self.catalog_path = str(catalog)
        self.pairs = pairs
        self.crop = crop
        self.ground_truth = ground_truth
        self.seed = int(seed)
        self.filters = filters
        self.epoch = 0
        self.items = self._list()
        if unseen_by is not None and not allow_seen:
            self._refuse_seen(unseen_by)

    def _refuse_seen(self, predictor):
        samples = [item if self.pairs == "clear" else item.sample for item in self.items]
        seen = sum(1 for sample in samples if predictor.saw(sample))
        if seen:
            runs = "; ".join(predictor.trained_by) or "its training"
            raise UsageError(
                f"{seen} of the {len(samples)} pairs are of frames {predictor.spec} was trained "
                f"on ({runs}): scoring it on them measures memory, not generalisation; give "
                f"allow_seen=True to take them anyway")

    def _list(self):
        catalog = Catalog(self.catalog_path)
        if self.pairs == "clear":
            items = catalog.samples(**self.filters)
            if self.ground_truth:
                items = [sample for sample in items if sample.has_ground_truth]
        else:
            items = catalog.renditions(status="done", **self.filters)
            if self.ground_truth:
                items = [rendition for rendition in items if rendition.sample.has_ground_truth]
        del catalog  # closes the connection before any worker exists
        if self.crop is not None:
            for item in items:
                sample = item if self.pairs == "clear" else item.sample
                if sample.width < self.crop[0] or sample.height < self.crop[1]:
                    raise UsageError(
                        f"crop: {self.crop[0]}x{self.crop[1]} is larger than "
                        f"{sample.files['left']} ({sample.width}x{sample.height})")
        return items

    # Pickled for spawned workers as what it was made from; listed again there.
    def __getstate__(self):
        state = dict(self.__dict__)
        del state["items"]
        return state

    def __setstate__(self, state):
        self.__dict__.update(state)
        self.items = self._list()

    def set_epoch(self, epoch):
        """Draws another set of crops: call it before each epoch (in the main process)."""
        self.epoch = int(epoch)

    def __len__(self):
        return len(self.items)

    def _window(self, index, width, height):
        if self.crop is None:
            return slice(0, height), slice(0, width)
        rng = np.random.default_rng([self.seed, self.epoch, index])
        x = int(rng.integers(0, width - self.crop[0] + 1))
        y = int(rng.integers(0, height - self.crop[1] + 1))
        return slice(y, y + self.crop[1]), slice(x, x + self.crop[0])

    def __getitem__(self, index):
        if not 0 <= index < len(self.items):
            raise IndexError(f"index {index} of a dataset of {len(self.items)} pairs")
        item = self.items[index]
        # The disparity is the one map an item holds: a KITTI 2015 frame's noc map and object map
        # are not decoded.
        frame = item.load(maps="disparity" if self.ground_truth else "none")
        rows, columns = self._window(index, frame.width, frame.height)

        def image(array):
            return torch.from_numpy(np.ascontiguousarray(array[rows, columns])).permute(2, 0, 1)

        result = {
            "left": image(frame.left),
            "right": image(frame.right),
            "sample_id": frame.sample_id,
            "rendition_id": frame.rendition_id,
            "label": frame.label,
        }
        if self.pairs == "paired":
            clear = item.sample.load(maps="none")
            result["clear_left"] = image(clear.left)
            result["clear_right"] = image(clear.right)
        if self.ground_truth:
            disparity = np.ascontiguousarray(frame.disparity[rows, columns])
            result["disparity"] = torch.from_numpy(disparity).unsqueeze(0)
            result["valid"] = torch.from_numpy(np.isfinite(disparity)).unsqueeze(0)
        return result
