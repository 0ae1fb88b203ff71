"""Pieces shared by the reference scripts of this folder (raft_stereo_reference.py, rose_reference.py).

deterministic_fill gives every state-dict tensor the pattern that tests/support/deterministic_weights.cpp
fills by name, so that a LibTorch network and the official Python one hold the same weights without a
checkpoint; read_ppm reads the 8-bit binary PPM test images without an imaging library.
"""
import math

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


def report_timing(forward, rounds):
    """For bench/model_forward: the best wall time of `rounds` calls of forward() after one
    warm-up, and the process's peak resident memory, as one line it parses."""
    import resource
    import time
    forward()
    best = float("inf")
    for _ in range(rounds):
        start = time.perf_counter()
        forward()
        best = min(best, time.perf_counter() - start)
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    print(f"timing: seconds={best:.4f} peak_mb={peak_mb:.1f}")
