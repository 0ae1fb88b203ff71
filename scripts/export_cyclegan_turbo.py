#!/usr/bin/env python3
r"""Export a CycleGAN-Turbo (img2img-turbo) translator to a TorchScript file rose-synth loads.

    python3 scripts/export_cyclegan_turbo.py --model day_to_night --weather night \
        --height 384 --width 1280 --out day_to_night.pt
    rose-synth run --db catalog.db --out adverse --translator torchscript:day_to_night.pt

Building the network needs what the toolkit never installs or downloads: PyTorch with diffusers,
peft and transformers (written for torch 2.1-2.3, diffusers 0.25, peft 0.9, transformers 4.36),
the img2img-turbo code (github.com/GaParmar/img2img-turbo, its src/ on PYTHONPATH), the SD-Turbo
weights in the Hugging Face cache and the CycleGAN-Turbo checkpoint (a released --model, which
img2img-turbo fetches into checkpoints/ unless it is there, or your own --checkpoint with its
--prompt and --direction). What the export does with it:

  * merges every LoRA adapter into its base weights (UNet and the direction's VAE);
  * sets diffusers' classic attention processor, so that a trace made with torch >= 2.0 has no
    aten::scaled_dot_product_attention, which LibTorch 1.13 cannot load;
  * asserts the scheduler's one-step setting (epsilon prediction, the single step at t = 999, no
    clipping) and keeps sqrt(alpha_bar) and sqrt(1 - alpha_bar) as buffers;
  * encodes with the VAE posterior's mean, not a sample, so that the file is deterministic;
  * bakes the caption's text embedding (the model's prompt for its direction) into the module;
  * traces on --device (cpu by default, in float32: the file then runs in the CPU-only LibTorch;
    --half only with a CUDA device: LibTorch 1.13's CPU has no Half convolution);
  * records multiple_of = 64 in rose.json: the UNet takes another code path when its latent is
    not a multiple of 8, so every size rose-synth feeds is padded to a multiple of 64;
  * verifies, before anything is written: traced against eager output at batch 1, 2 and 4 at the
    traced size and at a second size, and a reload with torch.jit.load (and a CPU forward of the
    reloaded file when it was traced for the CPU); then writes the file atomically.

Everything after the network is built (export_translator) takes any torch.nn.Module with the
translator contract: forward(x) on x [B, 3, H, W] in [-1, 1] returns the same shape and range.
tests/translate/export_translator_test.cc runs it on a small stand-in network.
"""

import argparse
import contextlib
import json
import os
import sys
import tempfile

import torch

RELEASED_MODELS = ("day_to_night", "night_to_day", "clear_to_rainy", "rainy_to_clear")
# Operators that torch >= 2.0 traces into graphs and LibTorch 1.13 does not know.
OPERATORS_MISSING_IN_LIBTORCH_1_13 = ("aten::scaled_dot_product_attention",
                                      "aten::_scaled_dot_product_attention")
VERIFIED_BATCHES = (1, 2, 4)


class ExportError(RuntimeError):
    """The module cannot become a translator file rose-synth would run; nothing was written."""


def _example(batch, height, width, device, dtype, seed):
    generator = torch.Generator().manual_seed(seed)
    x = torch.rand(batch, 3, height, width, generator=generator) * 2 - 1
    return x.to(device=device, dtype=dtype)


def _max_difference(a, b):
    return (a.float() - b.float()).abs().max().item()


def _check_output(output, x, where):
    if not isinstance(output, torch.Tensor):
        raise ExportError(f"{where}: forward returned {type(output).__name__}, not a tensor")
    if output.shape != x.shape:
        raise ExportError(f"{where}: forward returned shape {tuple(output.shape)} for an input of "
                          f"{tuple(x.shape)}; a translator returns the shape it is given")
    if not torch.isfinite(output).all():
        raise ExportError(f"{where}: forward returned NaN or infinite values")
    if output.min().item() < -1.001 or output.max().item() > 1.001:
        raise ExportError(f"{where}: forward returned values outside [-1, 1] "
                          f"({output.min().item():.3f} .. {output.max().item():.3f})")


def _check_operators(traced):
    used = {node.kind() for node in traced.inlined_graph.nodes()}
    missing = sorted(used.intersection(OPERATORS_MISSING_IN_LIBTORCH_1_13))
    if missing:
        raise ExportError(f"the traced graph uses {', '.join(missing)}, which LibTorch 1.13 cannot "
                          "load; trace the network with its classic attention (diffusers: "
                          "set_attn_processor(AttnProcessor()))")


def trace_and_verify(module, height, width, multiple_of, device="cpu", dtype=torch.float32,
                     tolerance=1e-3):
    """Traces `module` at batch 2 and height x width, then checks that the trace gives the eager
    output at every batch of VERIFIED_BATCHES, at that size and at one multiple_of larger on both
    sides. Raises ExportError naming the first disagreement."""
    if height % multiple_of or width % multiple_of:
        raise ExportError(f"--height {height} and --width {width} must be multiples of "
                          f"{multiple_of}, the padding rose-synth will apply")
    module = module.eval().to(device=device, dtype=dtype)
    with torch.no_grad():
        example = _example(2, height, width, device, dtype, seed=0)
        traced = torch.jit.trace(module, example, check_trace=False)
        _check_operators(traced)
        sizes = ((height, width), (height + multiple_of, width + multiple_of))
        for h, w in sizes:
            for batch in VERIFIED_BATCHES:
                x = _example(batch, h, w, device, dtype, seed=batch * 1000 + h + w)
                where = f"batch {batch} at {h}x{w}"
                torch.manual_seed(batch)  # the same draws, for a network with randomness
                eager = module(x)
                _check_output(eager, x, f"eager, {where}")
                torch.manual_seed(batch)
                difference = _max_difference(traced(x), eager)
                if difference > tolerance:
                    raise ExportError(
                        f"the trace differs from the eager network by {difference:.3g} at {where} "
                        f"(tolerance {tolerance:g}): the network takes a path that depends on its "
                        "input's size, which a trace does not keep; choose a multiple_of that "
                        "keeps every fed size on the traced path")
    return traced


def is_deterministic(module, height, width, device="cpu", dtype=torch.float32):
    """Whether two forwards of one input under different seeds agree exactly: rose-synth may then
    batch pairs together (rose.json "deterministic")."""
    x = _example(2, height, width, device, dtype, seed=5)
    with torch.no_grad():
        torch.manual_seed(1)
        first = module(x)
        torch.manual_seed(2)
        return torch.equal(first, module(x))


def write_translator(traced, out, metadata, eager=None, device="cpu", dtype=torch.float32,
                     tolerance=1e-3):
    """Saves `traced` with rose.json next to `out`, reloads it with torch.jit.load (on the CPU,
    and runs it there against `eager` when it was traced for the CPU), and only then renames it to
    `out`."""
    folder = os.path.dirname(os.path.abspath(out))
    handle, temporary = tempfile.mkstemp(prefix=".export-", suffix=".pt", dir=folder)
    os.close(handle)
    umask = os.umask(0)
    os.umask(umask)
    try:
        traced.save(temporary, _extra_files={"rose.json": json.dumps(metadata)})
        os.chmod(temporary, 0o666 & ~umask)  # as an ordinary file, not mkstemp's 0600
        extra = {"rose.json": ""}
        map_location = "cpu" if device == "cpu" else device
        reloaded = torch.jit.load(temporary, map_location=map_location, _extra_files=extra)
        if json.loads(extra["rose.json"]) != metadata:
            raise ExportError("the reloaded file's rose.json differs from what was written")
        if device == "cpu" and eager is not None:
            x = _example(1, metadata["traced_height"], metadata["traced_width"], device, dtype, 7)
            with torch.no_grad():
                torch.manual_seed(7)
                expected = eager(x)
                torch.manual_seed(7)
                difference = _max_difference(reloaded(x), expected)
            if difference > tolerance:
                raise ExportError(f"the reloaded file differs from the eager network by "
                                  f"{difference:.3g}")
        os.replace(temporary, out)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)


def export_translator(module, out, name, weather, height, width, multiple_of=8, max_side=None,
                      device="cpu", half=False, tolerance=1e-3):
    """Traces, verifies and writes any translator module; returns the rose.json written."""
    if not name:
        raise ExportError("a translator needs a name (rose-synth keys its renditions by it)")
    if half and not str(device).startswith("cuda"):
        raise ExportError("--half needs a CUDA --device: LibTorch 1.13's CPU has no Half "
                          "convolution or group norm, so every CPU forward of the file would fail")
    if max_side is not None and max_side < multiple_of:
        raise ExportError(f"--max-side {max_side} is below multiple_of {multiple_of}")
    dtype = torch.float16 if half else torch.float32
    traced = trace_and_verify(module, height, width, multiple_of, device, dtype, tolerance)
    metadata = {"name": name, "weather": weather, "multiple_of": multiple_of,
                "max_side": max_side, "input_range": [-1, 1],
                "deterministic": is_deterministic(module, height, width, device, dtype),
                "device": str(device),
                "dtype": "float16" if half else "float32", "traced_height": height,
                "traced_width": width, "exported_with_torch": torch.__version__}
    write_translator(traced, out, metadata, module, str(device), dtype, tolerance)
    return metadata


# ---- CycleGAN-Turbo: everything below needs diffusers, peft and img2img-turbo ----------------


@contextlib.contextmanager
def cuda_calls_stay_on_the_cpu():
    """img2img-turbo builds its model with .cuda() and device="cuda" throughout, and its
    checkpoints hold CUDA tensors; on a machine without CUDA those calls keep tensors on the CPU
    while it is built."""
    if torch.cuda.is_available():
        yield
        return

    def on_cpu(device):
        return "cpu" if device is not None and str(device).startswith("cuda") else device

    saved = (torch.Tensor.cuda, torch.nn.Module.cuda, torch.tensor, torch.Tensor.to, torch.load)
    original_tensor, original_to, original_load = torch.tensor, torch.Tensor.to, torch.load

    def tensor(*args, **kwargs):
        kwargs["device"] = on_cpu(kwargs.get("device"))
        return original_tensor(*args, **kwargs)

    def to(self, *args, **kwargs):
        args = tuple(on_cpu(a) if isinstance(a, (str, torch.device)) else a for a in args)
        if "device" in kwargs:
            kwargs["device"] = on_cpu(kwargs["device"])
        return original_to(self, *args, **kwargs)

    def load(*args, **kwargs):
        kwargs.setdefault("map_location", "cpu")
        return original_load(*args, **kwargs)

    torch.Tensor.cuda = lambda self, *args, **kwargs: self
    torch.nn.Module.cuda = lambda self, *args, **kwargs: self
    torch.tensor, torch.Tensor.to, torch.load = tensor, to, load
    try:
        yield
    finally:
        torch.Tensor.cuda, torch.nn.Module.cuda, torch.tensor, torch.Tensor.to, torch.load = saved


def merge_lora(module):
    """Merges every peft LoRA adapter into its base layer, so the traced graph has no adapters."""
    from peft.tuners.tuners_utils import BaseTunerLayer

    for child in module.modules():
        if isinstance(child, BaseTunerLayer) and not child.merged:
            child.merge()


def one_step_scheduler_terms(scheduler, timesteps):
    """sqrt(alpha_bar) and sqrt(1 - alpha_bar) of the single step, after checking that it is the
    one-step epsilon-prediction DDPM step CycleGAN-Turbo was trained with."""
    config = scheduler.config
    if config.prediction_type != "epsilon":
        raise ExportError(f"the scheduler predicts {config.prediction_type!r}, not 'epsilon'")
    if getattr(config, "clip_sample", False) or getattr(config, "thresholding", False):
        raise ExportError("the scheduler clips or thresholds its sample; the export does neither")
    steps = [int(t) for t in scheduler.timesteps.flatten().tolist()]
    model_steps = [int(t) for t in timesteps.flatten().tolist()]
    if steps != [999] or model_steps != [999]:
        raise ExportError(f"expected the single step t = 999, found scheduler {steps}, model "
                          f"{model_steps}")
    alpha_bar = scheduler.alphas_cumprod[999].double()
    return alpha_bar.sqrt().float(), (1 - alpha_bar).sqrt().float()


class OneStepTranslator(torch.nn.Module):
    """The CycleGAN-Turbo generator of one direction, deterministic and prompt-free."""

    def __init__(self, vae, unet, text_embedding, sqrt_alpha, sqrt_one_minus_alpha):
        super().__init__()
        self.vae, self.unet = vae, unet
        self.register_buffer("timestep", torch.tensor([999], dtype=torch.long))
        self.register_buffer("text_embedding", text_embedding)
        self.register_buffer("sqrt_alpha", sqrt_alpha)
        self.register_buffer("sqrt_one_minus_alpha", sqrt_one_minus_alpha)
        self.scaling = float(vae.config.scaling_factor)

    def forward(self, x):
        latent = self.vae.encode(x).latent_dist.mean * self.scaling  # the mean: deterministic
        text = self.text_embedding.expand(x.shape[0], -1, -1)
        noise = self.unet(latent, self.timestep, encoder_hidden_states=text).sample
        # One DDPM step from t = 999 to the end is the epsilon model's estimate of x0.
        denoised = (latent - self.sqrt_one_minus_alpha * noise) / self.sqrt_alpha
        # The decoder reads the encoder's skip activations, as img2img-turbo's VAE_decode does.
        self.vae.decoder.incoming_skip_acts = self.vae.encoder.current_down_blocks
        return self.vae.decode(denoised / self.scaling).sample.clamp(-1, 1)


def build_cyclegan_turbo(args):
    """The released or given CycleGAN-Turbo as a OneStepTranslator on the CPU, with its name."""
    from cyclegan_turbo import CycleGAN_Turbo  # img2img-turbo's src/
    from diffusers.models.attention_processor import AttnProcessor

    with cuda_calls_stay_on_the_cpu():
        if args.checkpoint:
            model = CycleGAN_Turbo(pretrained_path=args.checkpoint)
        else:
            model = CycleGAN_Turbo(pretrained_name=args.model)
    model = model.eval().to("cpu").float()
    # Upstream leaves the direction and caption unset for a custom checkpoint.
    direction = args.direction or model.direction
    caption = args.prompt or model.caption
    if direction not in ("a2b", "b2a"):
        raise ExportError("--direction a2b or b2a is needed with --checkpoint")
    if args.model and args.direction and args.direction != model.direction:
        raise ExportError(f"{args.model} translates {model.direction}, not {args.direction}")
    vae = model.vae if direction == "a2b" else model.vae_b2a
    for part in (model.unet, vae):
        merge_lora(part)
        part.set_attn_processor(AttnProcessor())
    model.sched.alphas_cumprod = model.sched.alphas_cumprod.cpu()
    sqrt_alpha, sqrt_one_minus_alpha = one_step_scheduler_terms(model.sched, model.timesteps.cpu())
    tokens = model.tokenizer(caption, max_length=model.tokenizer.model_max_length,
                             padding="max_length", truncation=True, return_tensors="pt")
    with torch.no_grad():
        embedding = model.text_encoder.to("cpu")(tokens.input_ids)[0]
    translator = OneStepTranslator(vae, model.unet, embedding, sqrt_alpha, sqrt_one_minus_alpha)
    # The VAE halves the image three times and the UNet the latent three more: 8 x 8.
    vae_factor = 2 ** (len(vae.config.block_out_channels) - 1)
    unet_factor = 2 ** (len(model.unet.config.block_out_channels) - 1)
    name = args.name or (os.path.splitext(os.path.basename(args.checkpoint))[0]
                         if args.checkpoint else args.model)
    return translator, name, vae_factor * unet_factor


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--model", choices=RELEASED_MODELS, help="a released CycleGAN-Turbo")
    source.add_argument("--checkpoint", help="your own CycleGAN-Turbo .pkl")
    parser.add_argument("--prompt", help="the caption of the direction (required with --checkpoint)")
    parser.add_argument("--direction", choices=["a2b", "b2a"],
                        help="required with --checkpoint; a released model knows its own")
    parser.add_argument("--name", help="the translator's name in the catalog and in folders "
                                       "(default: the model or checkpoint name)")
    parser.add_argument("--weather", required=True, help="label of the outputs: night, rain, ...")
    parser.add_argument("--height", type=int, default=384)
    parser.add_argument("--width", type=int, default=1280)
    parser.add_argument("--max-side", type=int, help="rose-synth downscales pairs above this")
    parser.add_argument("--device", default="cpu", help="the device the file will run on")
    parser.add_argument("--half", action="store_true", help="float16 (CUDA devices only)")
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    if args.checkpoint and not (args.prompt and args.direction):
        parser.error("--checkpoint needs --prompt and --direction (upstream sets neither)")
    try:
        translator, name, multiple_of = build_cyclegan_turbo(args)
        metadata = export_translator(translator, args.out, name, args.weather, args.height,
                                     args.width, multiple_of, args.max_side, args.device,
                                     args.half)
    except ExportError as error:
        sys.exit(f"export_cyclegan_turbo: {error}")
    except ImportError as error:
        sys.exit(f"export_cyclegan_turbo: {error}; building CycleGAN-Turbo needs diffusers, peft, "
                 "transformers and img2img-turbo's src/ on PYTHONPATH (see --help)")
    except OSError as error:
        sys.exit(f"export_cyclegan_turbo: {error}")
    print(f"wrote {args.out}: {json.dumps(metadata)}")


if __name__ == "__main__":
    main()
