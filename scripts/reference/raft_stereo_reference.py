#!/usr/bin/python3
"""Reference disparities of the official RAFT-Stereo code, for tests/model/raft_stereo_reference_test.

Builds the official network (princeton-vl/RAFT-Stereo, its core/ folder given with --official; the
code is not part of this repository) with a given configuration, fills every weight with the
deterministic pattern that tests/support/deterministic_weights.cpp also uses, runs its test-mode
forward on a stereo pair and writes the upsampled flow as float32 .npy. Run it with Debian's
python3-torch:

  /usr/bin/python3 scripts/reference/raft_stereo_reference.py --official /path/to/RAFT-Stereo \
      --left L.ppm --right R.ppm --out flow.npy [--hidden 32 --levels 2 --radius 2 --iters 4]
"""
import argparse
import os
import sys
import types

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reference_common import deterministic_fill, read_ppm, report_timing  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--official", required=True, help="folder holding the official core/")
    parser.add_argument("--left", required=True)
    parser.add_argument("--right", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--hidden", type=int, default=128)
    parser.add_argument("--levels", type=int, default=4)
    parser.add_argument("--radius", type=int, default=4)
    parser.add_argument("--gru-layers", type=int, default=3)
    parser.add_argument("--iters", type=int, default=32)
    parser.add_argument("--time", type=int, default=0,
                        help="only time the forward: best of N after a warm-up (bench/model_forward)")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--corr", default="reg", choices=["reg", "alt"])
    parser.add_argument("--slow-fast-gru", action="store_true")
    parser.add_argument("--shared-backbone", action="store_true")
    parser.add_argument("--context-norm", default="batch")
    options = parser.parse_args()

    # Modules the official code imports but its forward does not use.
    sys.modules.setdefault("opt_einsum", types.SimpleNamespace(contract=None))
    scipy = types.ModuleType("scipy")
    scipy.interpolate = None
    sys.modules.setdefault("scipy", scipy)
    sys.path.insert(0, options.official)
    from core.raft_stereo import RAFTStereo

    args = types.SimpleNamespace(
        hidden_dims=[options.hidden] * 3, corr_implementation=options.corr,
        shared_backbone=options.shared_backbone, corr_levels=options.levels,
        corr_radius=options.radius, n_downsample=2, context_norm=options.context_norm,
        slow_fast_gru=options.slow_fast_gru, n_gru_layers=options.gru_layers,
        mixed_precision=False)
    torch.set_num_threads(options.threads)
    network = RAFTStereo(args)
    deterministic_fill(network)
    network.eval()
    left = torch.from_numpy(read_ppm(options.left).copy()).permute(2, 0, 1)[None].float()
    right = torch.from_numpy(read_ppm(options.right).copy()).permute(2, 0, 1)[None].float()
    if options.time:
        with torch.no_grad():
            report_timing(lambda: network(left, right, iters=options.iters, test_mode=True),
                          options.time)
        return
    with torch.no_grad():
        _, flow = network(left, right, iters=options.iters, test_mode=True)
    np.save(options.out, flow[0, 0].numpy().astype(np.float32))
    print(f"{options.out}: flow {tuple(flow.shape)}, min {flow.min():.4f}, max {flow.max():.4f}")


if __name__ == "__main__":
    main()
