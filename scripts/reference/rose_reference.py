#!/usr/bin/python3
"""Reference disparities of the released RoSe code, for the LibTorch RoSe network's parity tests.

Builds the released network (cocowy1/RoSe-Robust-Self-supervised-Stereo-Matching-under-Adverse-Weather-
Conditions, the folder holding its models/ and utils/ given with --official; the code is not part of this
repository): RAFT-Stereo with a frozen Depth-Anything-V2 (DINOv2 + DPT) feature backbone and the AFEM
enhancement block. The backbone is built from flags instead of the checkpoint path hard-coded in the
released Feature class, and nothing is loaded: every weight gets the deterministic pattern that
tests/support/deterministic_weights.cpp also uses. The script runs the test-mode forward on a stereo pair
(RGB / 255, then ImageNet mean and std, in float32; sides multiples of 32, no padding is done) and
writes float32 .npy files:

  PREFIX.disparity.npy   [H, W]    the last prediction, positive disparity
  PREFIX.vfm0..3.npy     [C, h, w] the backbone outputs of the left view, in the returned order
                                   (1/32, 1/16, 1/8, 1/4 of the input)
  PREFIX.fmap1.npy       [C, h, w] the left matching features after the enhancement block

--variant paper enables the amplitude convolution that the released FGMBlock has commented out. Run it
with Debian's python3-torch:

  /usr/bin/python3 scripts/reference/rose_reference.py --official /path/to/RoSe \\
      --left L.ppm --right R.ppm --out /tmp/rose [--vfm vitb --iters 32 --keys keys.txt]
  /usr/bin/python3 scripts/reference/rose_reference.py --official /path/to/RoSe \\
      --left L.ppm --right R.ppm --out /tmp/rose-tiny --vfm custom --vit-dim 32 --vit-depth 4 \\
      --vit-heads 2 --vit-grid 4 --taps 0,1,2,3 --dpt-channels 8,16,24,32 --features 16 \\
      --gru-layers 2 --levels 2 --radius 2 --iters 3
"""
import argparse
import functools
import inspect
import os
import sys
import textwrap
import types

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reference_common import deterministic_fill, read_ppm, report_timing  # noqa: E402

# The Depth-Anything-V2 presets: ViT size, DPT projection channels, DPT features, tapped blocks.
VFM_PRESETS = {
    "vits": dict(dim=384, depth=12, heads=6, channels=[48, 96, 192, 384], features=64, taps=[2, 5, 8, 11]),
    "vitb": dict(dim=768, depth=12, heads=12, channels=[96, 192, 384, 768], features=128, taps=[2, 5, 8, 11]),
    "vitl": dict(dim=1024, depth=24, heads=16, channels=[256, 512, 1024, 1024], features=256,
                 taps=[4, 11, 17, 23]),
}
MEAN = (0.485, 0.456, 0.406)
STD = (0.229, 0.224, 0.225)


def int_list(text):
    return [int(part) for part in text.split(",")]


def stub_missing_modules():
    """Modules the released code imports at module level but its test-mode forward does not use."""
    def stub(name, **attributes):
        if name in sys.modules:
            return
        try:
            __import__(name)
        except ImportError:
            module = types.ModuleType(name)
            module.__dict__.update(attributes)
            sys.modules[name] = module

    stub("timm")                                            # models/extractor.py: import timm
    stub("matplotlib")                                      # models/robust_raft.py: matplotlib.pyplot
    stub("matplotlib.pyplot")
    if not hasattr(sys.modules["matplotlib"], "pyplot"):
        sys.modules["matplotlib"].pyplot = sys.modules["matplotlib.pyplot"]
    stub("opt_einsum", contract=None)                       # models/update.py: from opt_einsum import contract
    stub("cv2", INTER_AREA=3, INTER_CUBIC=2, INTER_NEAREST=0)   # depthanything_v2 dpt.py, util/transform.py
    stub("torchvision")                                     # depthanything_v2/dpt.py: Compose
    stub("torchvision.transforms", Compose=None)
    if not hasattr(sys.modules["torchvision"], "transforms"):
        sys.modules["torchvision"].transforms = sys.modules["torchvision.transforms"]


def build_depth_anything(options):
    """The released DepthAnythingV2 for a preset, or around a DinoVisionTransformer built from flags."""
    from models.depthanything_v2 import dinov2, dpt

    if options.vfm != "custom":
        model = {"vits": dpt.damv2_small, "vitb": dpt.damv2_base, "vitl": dpt.damv2_large}[options.vfm]()
        preset, vit = VFM_PRESETS[options.vfm], model.pretrained
        built = dict(dim=vit.embed_dim, depth=len(vit.blocks), heads=vit.num_heads,
                     channels=[conv.out_channels for conv in model.depth_head.projects],
                     features=model.depth_head.scratch.layer1_rn.out_channels,
                     taps=list(model.intermediate_layer_idx[model.encoder]))
        if built != preset:
            raise SystemExit(f"the released damv2 class for {options.vfm} is {built}, not {preset}")
        return model

    vit = dinov2.DinoVisionTransformer(
        img_size=14 * options.vit_grid, patch_size=14, embed_dim=options.vit_dim, depth=options.vit_depth,
        num_heads=options.vit_heads, mlp_ratio=4,
        block_fn=functools.partial(dinov2.Block, attn_class=dinov2.MemEffAttention),
        init_values=1.0, ffn_layer="mlp", block_chunks=0, num_register_tokens=0,
        interpolate_antialias=False, interpolate_offset=0.1)
    released_dinov2 = dpt.DINOv2
    dpt.DINOv2 = lambda model_name: vit
    try:
        model = dpt.DepthAnythingV2(encoder="vitb", features=options.features,
                                    out_channels=options.dpt_channels, use_bn=False, use_clstoken=False)
    finally:
        dpt.DINOv2 = released_dinov2
    model.encoder = "custom"
    model.intermediate_layer_idx["custom"] = list(options.taps)
    return model


def patch_backbone(options):
    """Feature.__init__ without the hard-coded torch.load: the model from the flags, frozen, in eval mode."""
    from models.depthanything_v2 import dpt

    def feature_init(self, model_name, model_path=None):
        dpt.SubModule.__init__(self)
        self.model = build_depth_anything(options)
        for _, param in self.model.named_parameters():
            param.requires_grad = False
        self.model.eval()

    dpt.Feature.__init__ = feature_init


def patch_paper_fgm():
    """The released FGMBlock.forward with its commented-out amplitude convolution enabled."""
    from models import components

    source = textwrap.dedent(inspect.getsource(components.FGMBlock.forward))
    disabled = "# magnitude_map = self.conv_layer(magnitude_map)"
    if source.count(disabled) != 1:
        raise SystemExit("FGMBlock.forward: the commented-out amplitude line was not found exactly once")
    source = source.replace(disabled, "magnitude_map = self.conv_layer(magnitude_map)")
    namespace = {}
    exec(compile(source, inspect.getsourcefile(components.FGMBlock), "exec"), vars(components), namespace)
    components.FGMBlock.forward = namespace["forward"]


def read_image(path):
    """[1, 3, H, W] float32: RGB / 255, then (x - mean) / std."""
    image = torch.from_numpy(read_ppm(path).copy()).permute(2, 0, 1)[None].float() / 255.0
    mean = torch.tensor(MEAN, dtype=torch.float32).view(1, 3, 1, 1)
    std = torch.tensor(STD, dtype=torch.float32).view(1, 3, 1, 1)
    return (image - mean) / std


def time_training_step(network, left, right, options):
    """One supervised step as RAFT-Stereo's train_stereo.py takes it (BatchNorm frozen, gamma 0.9
    weights, mean |error| over valid pixels, AdamW), on the pair repeated --batch times."""
    if not torch.cuda.is_available():
        # The released training forward moves its upsampling temperature to the GPU (.cuda()).
        torch.Tensor.cuda = lambda self, *args, **kwargs: self
    left, right = left.repeat(options.batch, 1, 1, 1), right.repeat(options.batch, 1, 1, 1)
    target = torch.full((options.batch, 1) + tuple(left.shape[2:]), 10.0)
    trained = [p for p in network.parameters() if p.requires_grad]
    optimizer = torch.optim.AdamW(trained, lr=2e-4, weight_decay=1e-5, eps=1e-8)
    network.train()
    for module in network.modules():
        if isinstance(module, torch.nn.BatchNorm2d):
            module.eval()

    def step():
        optimizer.zero_grad()
        predictions = network(left, right, iters=options.iters)["disp_preds"]
        loss = sum(0.9 ** (len(predictions) - 1 - i) * (p - target).abs().mean()
                   for i, p in enumerate(predictions))
        loss.backward()
        torch.nn.utils.clip_grad_norm_(trained, 1.0)
        optimizer.step()

    report_timing(step, options.train_step)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--official", required=True, help="folder holding the released models/ and utils/")
    parser.add_argument("--left", required=True)
    parser.add_argument("--right", required=True)
    parser.add_argument("--out", required=True, help="prefix of the .npy files")
    parser.add_argument("--vfm", default="vitb", choices=["vits", "vitb", "vitl", "custom"])
    parser.add_argument("--vit-dim", type=int)
    parser.add_argument("--vit-depth", type=int)
    parser.add_argument("--vit-heads", type=int)
    parser.add_argument("--vit-grid", type=int, help="side of the pos_embed grid (img_size 14 * grid)")
    parser.add_argument("--taps", type=int_list, help="tapped ViT blocks, a,b,c,d")
    parser.add_argument("--dpt-channels", type=int_list, help="DPT projection channels, c1,c2,c3,c4")
    parser.add_argument("--features", type=int, help="DPT features")
    parser.add_argument("--gru-layers", type=int, default=3)
    parser.add_argument("--levels", type=int, default=4)
    parser.add_argument("--radius", type=int, default=4)
    parser.add_argument("--iters", type=int, default=32)
    parser.add_argument("--time", type=int, default=0,
                        help="only time the forward: best of N after a warm-up (bench/model_forward)")
    parser.add_argument("--train-step", type=int, default=0,
                        help="only time a supervised training step (train-mode forward, sequence L1 "
                             "to a constant disparity, backward, AdamW): best of N after a warm-up "
                             "(bench/train_step)")
    parser.add_argument("--batch", type=int, default=1, help="--train-step: the pair repeated this often")
    parser.add_argument("--context-norm", default="instance")
    parser.add_argument("--enhancement", type=int, default=1, choices=[0, 1])
    parser.add_argument("--variant", default="released", choices=["released", "paper"])
    parser.add_argument("--keys", help="write every state-dict entry as name<TAB>shape to this file")
    parser.add_argument("--threads", type=int, default=2)
    options = parser.parse_args()

    custom = ["vit_dim", "vit_depth", "vit_heads", "vit_grid", "taps", "dpt_channels", "features"]
    if options.vfm == "custom":
        missing = [name for name in custom if getattr(options, name) is None]
        if missing:
            parser.error("--vfm custom needs " + ", ".join("--" + name.replace("_", "-") for name in missing))
        if len(options.taps) != 4 or len(options.dpt_channels) != 4:
            parser.error("--taps and --dpt-channels take four values")
    else:
        given = [name for name in custom if getattr(options, name) is not None]
        if given:
            parser.error(f"--vfm {options.vfm} is a preset; these flags need --vfm custom: "
                         + ", ".join("--" + name.replace("_", "-") for name in given))
        options.features = VFM_PRESETS[options.vfm]["features"]

    stub_missing_modules()
    sys.dont_write_bytecode = True  # leave the released folder as it is
    sys.path.insert(0, options.official)
    from models.robust_raft import Robust_RAFT

    patch_backbone(options)
    if options.variant == "paper":
        patch_paper_fgm()

    args = types.SimpleNamespace(
        hidden_dims=[128] * 4, VFM_dims=[options.features] * 4, n_downsample=2,
        n_gru_layers=options.gru_layers, corr_levels=options.levels, corr_radius=options.radius,
        context_norm=options.context_norm, enhancement=bool(options.enhancement), shared_backbone=False,
        slow_fast_gru=False, mixed_precision=False, proxy=False, vfm_type="damv2",
        corr_implementation="reg", max_disp=192)
    torch.set_num_threads(options.threads)
    network = Robust_RAFT(args)
    deterministic_fill(network)
    network.eval()

    if options.keys:
        with open(options.keys, "w") as keys:
            for name, tensor in sorted(network.state_dict().items()):
                keys.write(f"{name}\t{','.join(str(size) for size in tensor.shape)}\n")

    if options.train_step:
        time_training_step(network, read_image(options.left), read_image(options.right), options)
        return

    if options.time:
        left, right = read_image(options.left), read_image(options.right)
        with torch.no_grad():
            report_timing(lambda: network(left, right, iters=options.iters, test_mode=True),
                          options.time)
        return

    captured = {}
    network.backbone.register_forward_hook(lambda module, inputs, output: captured.update(vfm=output))
    left, right = read_image(options.left), read_image(options.right)
    with torch.no_grad():
        outputs = network(left, right, iters=options.iters, test_mode=True)
    disparity = outputs["disp_preds"][-1][0, 0]
    vfm = [level[0] for level in captured["vfm"]]
    fmap1 = outputs["fmap1"][0]

    np.save(options.out + ".disparity.npy", disparity.numpy().astype(np.float32))
    for index, level in enumerate(vfm):
        np.save(f"{options.out}.vfm{index}.npy", level.numpy().astype(np.float32))
    np.save(options.out + ".fmap1.npy", fmap1.numpy().astype(np.float32))

    finite = all(bool(torch.isfinite(t).all()) for t in [disparity, fmap1, *vfm])
    print(f"{options.out}: disparity {tuple(disparity.shape)}, min {disparity.min():.4f}, "
          f"max {disparity.max():.4f}; vfm {[tuple(level.shape) for level in vfm]}; "
          f"fmap1 {tuple(fmap1.shape)}; {'all finite' if finite else 'NON-FINITE values'}; "
          f"{len(network.state_dict())} state-dict entries")


if __name__ == "__main__":
    main()
