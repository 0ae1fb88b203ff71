#!/usr/bin/python3
"""Reference disparities of the official RAFT-Stereo code, for tests/model/raft_stereo_reference_test.

Builds the official network (princeton-vl/RAFT-Stereo, its core/ folder given with --official; the
code is not part of this repository) with a given configuration, fills every weight with the
deterministic pattern that tests/model/deterministic_weights.cpp also uses, runs its test-mode
forward on a stereo pair and writes the upsampled flow as float32 .npy. Run it with Debian's
python3-torch:

  /usr/bin/python3 scripts/reference/raft_stereo_reference.py --official /path/to/RAFT-Stereo \
      --left L.ppm --right R.ppm --out flow.npy [--hidden 32 --levels 2 --radius 2 --iters 4]
"""
import argparse
import math
import sys
import types

import numpy as np
import torch


def deterministic_fill(module):
    """Every tensor of the state dict from its name: sin(0.7071 i + phase), scaled by its role."""
    with torch.no_grad():
        for name, tensor in sorted(module.state_dict().items()):
            if name.endswith("num_batches_tracked"):
                continue
            phase = (sum(name.encode()) % 997) * 0.001
            base = np.sin(0.7071 * np.arange(tensor.numel(), dtype=np.float64) + phase)
            if name.endswith("running_var"):
                values = 1.0 + 0.25 * (base + 1.0)
            elif name.endswith("running_mean"):
                values = 0.1 * base
            elif name.endswith("bias"):
                values = 0.05 * base
            elif tensor.dim() == 1:
                values = 1.0 + 0.1 * base
            else:
                fan_in = tensor.numel() // tensor.shape[0]
                values = base * math.sqrt(6.0 / fan_in)
            tensor.copy_(torch.from_numpy(values.astype(np.float32)).view(tensor.shape))


def read_ppm(path):
    """A binary PPM (P6, 8-bit), the one image format read here without an imaging library."""
    data = open(path, "rb").read()
    fields, position = [], 0
    while len(fields) < 4:
        while data[position:position + 1].isspace():
            position += 1
        if data[position:position + 1] == b"#":
            position = data.index(b"\n", position)
            continue
        end = position
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[position:end])
        position = end
    if fields[0] != b"P6" or int(fields[3]) != 255:
        raise SystemExit(f"{path}: not an 8-bit binary PPM")
    width, height = int(fields[1]), int(fields[2])
    pixels = np.frombuffer(data, np.uint8, width * height * 3, position + 1)
    return pixels.reshape(height, width, 3)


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
    torch.set_num_threads(2)
    network = RAFTStereo(args)
    deterministic_fill(network)
    network.eval()
    left = torch.from_numpy(read_ppm(options.left).copy()).permute(2, 0, 1)[None].float()
    right = torch.from_numpy(read_ppm(options.right).copy()).permute(2, 0, 1)[None].float()
    with torch.no_grad():
        _, flow = network(left, right, iters=options.iters, test_mode=True)
    np.save(options.out, flow[0, 0].numpy().astype(np.float32))
    print(f"{options.out}: flow {tuple(flow.shape)}, min {flow.min():.4f}, max {flow.max():.4f}")


if __name__ == "__main__":
    main()
