"""Runs scripts/export_cyclegan_turbo.py's export on small stand-in networks (no diffusers).

    python3 export_translator_stand_in.py SCRIPTS_DIR OUT.pt

Writes OUT.pt from a small encoder-decoder with the translator contract, and checks that the
export refuses, writing nothing, what rose-synth could not run. Exits non-zero on any surprise.
"""

import os
import sys

import torch
import torch.nn.functional as F

sys.path.insert(0, sys.argv[1])
import export_cyclegan_turbo as exporter  # noqa: E402

out = sys.argv[2]
folder = os.path.dirname(os.path.abspath(out))


class StandIn(torch.nn.Module):
    """Two stride-2 stages down, back up to the skip's size, tanh: an image-to-image network."""

    def __init__(self):
        super().__init__()
        torch.manual_seed(3)
        self.down1 = torch.nn.Conv2d(3, 8, 3, stride=2, padding=1)
        self.down2 = torch.nn.Conv2d(8, 16, 3, stride=2, padding=1)
        self.norm = torch.nn.GroupNorm(4, 16)
        self.up = torch.nn.Conv2d(16 + 8, 8, 3, padding=1)
        self.out = torch.nn.Conv2d(8 + 3, 3, 3, padding=1)

    def forward(self, x):
        a = F.silu(self.down1(x))
        b = F.silu(self.norm(self.down2(a)))
        b = F.interpolate(b, scale_factor=2.0, mode="nearest")
        a = F.silu(self.up(torch.cat([b, a], 1)))
        a = F.interpolate(a, scale_factor=2.0, mode="nearest")
        return torch.tanh(self.out(torch.cat([a, x], 1)))


class SizeBranch(StandIn):
    """Takes another path when the width is not a multiple of 16, as diffusers' UNet does when its
    latent is not a multiple of 8: a trace keeps only the path of its example."""

    def forward(self, x):
        if x.shape[-1] % 16 != 0:
            return -x
        return super().forward(x)


class Shrinking(torch.nn.Module):
    def forward(self, x):
        return x[:, :, 1:, :]


def expect_refused(words, **kwargs):
    target = os.path.join(folder, "refused.pt")
    arguments = dict(module=StandIn(), out=target, name="refused", weather="night", height=32,
                     width=48, multiple_of=8)
    arguments.update(kwargs)
    try:
        exporter.export_translator(**arguments)
    except exporter.ExportError as error:
        if words not in str(error):
            sys.exit(f"expected an error with {words!r}, got: {error}")
        print(f"refused as expected: {error}")
    else:
        sys.exit(f"expected the export to refuse ({words})")
    if os.path.exists(target) or any(f.startswith(".export-") for f in os.listdir(folder)):
        sys.exit("a refused export left a file behind")


metadata = exporter.export_translator(StandIn(), out, name="stand-in", weather="night", height=32,
                                      width=48, multiple_of=8)
print(f"exported: {metadata}")
assert metadata["multiple_of"] == 8 and metadata["device"] == "cpu", metadata
assert metadata["deterministic"] is True, metadata


class Noisy(StandIn):
    """Draws noise in its forward: exportable, but rose-synth must not batch its pairs."""

    def forward(self, x):
        return (super().forward(x) * 0.9 + 0.05 * torch.randn_like(x)).clamp(-1, 1)


noisy = exporter.export_translator(Noisy(), os.path.join(folder, "noisy.pt"), name="noisy",
                                   weather="night", height=32, width=48, multiple_of=8)
assert noisy["deterministic"] is False, noisy

expect_refused("needs a CUDA --device", half=True)
expect_refused("differs from the eager network", module=SizeBranch())
expect_refused("returned shape", module=Shrinking())
expect_refused("must be multiples of 8", height=30)
expect_refused("needs a name", name="")


class BuiltForCuda(torch.nn.Module):
    """Built as img2img-turbo builds its model: .cuda() and device="cuda" everywhere."""

    def __init__(self):
        super().__init__()
        self.conv = torch.nn.Conv2d(3, 3, 1).cuda()
        self.register_buffer("step", torch.tensor([999], device="cuda").long())
        self.register_buffer("scale", torch.ones(1).to("cuda").cuda())


if not torch.cuda.is_available():
    saved = os.path.join(folder, "state.pt")
    torch.save({"step": torch.tensor([999])}, saved)
    with exporter.cuda_calls_stay_on_the_cpu():
        built = BuiltForCuda()
        loaded = torch.load(saved)
    assert built.step.device.type == "cpu" and built.scale.device.type == "cpu"
    assert loaded["step"].device.type == "cpu"
    os.remove(saved)
    assert torch.tensor(1).device.type == "cpu"
    try:
        torch.zeros(1).cuda()
    except (AssertionError, RuntimeError):
        print("cuda calls are restored after the build")
    else:
        sys.exit("cuda_calls_stay_on_the_cpu left .cuda() patched")
print("stand-in export checks passed")
