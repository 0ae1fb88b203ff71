"""A sample catalog for the tests, made by the tools as a user makes one."""

import os
import shutil
import subprocess
import tempfile
import unittest

import rose_stereo

TOOLS = os.environ.get("ROSE_TOOLS", os.path.join("build", "tools"))
MANIFESTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "manifests")
HAS_TORCH = os.path.exists(os.path.join(TOOLS, "rose-train"))


def tool(name, *arguments):
    """Runs build/tools/NAME with the arguments; its stdout, or an error with its stderr."""
    command = [os.path.join(TOOLS, name), *[str(argument) for argument in arguments]]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(command)}: exit {result.returncode}\n{result.stderr}")
    return result.stdout


class SampleCatalog:
    """Street-scene pairs at 96x48 in KITTI 2015's layout, indexed, with fog and night renditions
    made from depth SGBM estimated (rose-synth run --depth sgbm)."""

    def __init__(self, frames=3, db="c.db", seed=1):
        self.folder = tempfile.mkdtemp(prefix="rose-python-")
        self.root = os.path.join(self.folder, "sample")
        self.db = os.path.join(self.folder, db)
        os.makedirs(os.path.dirname(self.db), exist_ok=True)
        self.renders = os.path.join(self.folder, "renders")
        tool("rose-synth", "sample", "--out", self.root, "--frames", frames, "--size", "96x48",
             "--seed", seed)
        tool("rose-synth", "index", "--quiet", "--db", self.db, "--dataset", "kitti2015",
             "--root", self.root)
        tool("rose-synth", "run", "--quiet", "--db", self.db, "--weather", "fog,night",
             "--depth", "sgbm", "--out", self.renders)

    def pretrained(self):
        """A rose-train checkpoint of one pre-training step on this catalog (the small network)."""
        out = os.path.join(self.folder, "pretrain")
        tool("rose-train", "run", "--quiet", "--manifest",
             os.path.join(MANIFESTS, "train", "sample-pretrain.yaml"), "--out", out,
             "--set", "catalog=" + self.db, "--set", "crop=64,32", "--set", "steps=1",
             "--set", "train_iterations=2", "--set", "validate_every=0", "--set", "threads=1")
        return os.path.join(out, "last.ckpt")

    def close(self):
        shutil.rmtree(self.folder, ignore_errors=True)


class SampleCatalogTest(unittest.TestCase):
    """Tests over one SampleCatalog of `frames` pairs, made once for the class and opened."""

    frames = 3

    @classmethod
    def setUpClass(cls):
        cls.data = SampleCatalog(frames=cls.frames)
        cls.catalog = rose_stereo.Catalog(cls.data.db)

    @classmethod
    def tearDownClass(cls):
        cls.data.close()
