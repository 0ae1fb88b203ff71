#!/usr/bin/env python3
"""Export a CycleGAN-Turbo (img2img-turbo) translator to TorchScript for rose-synth.

    python3 scripts/export_cyclegan_turbo.py --model day_to_night --weather night \
        --height 376 --width 1248 --out day_to_night.pt
    rose-synth run --db catalog.db --out adverse --translator torchscript:day_to_night.pt

Written for: Python 3.10, torch 2.1-2.3, diffusers 0.25, peft 0.9, transformers 4.36, and the
img2img-turbo code (github.com/GaParmar/img2img-turbo, src/ on PYTHONPATH) whose CycleGAN_Turbo
class loads the released checkpoints day_to_night, night_to_day, clear_to_rainy, rainy_to_clear
(or your own with --checkpoint). It needs those packages and the weights, which the toolkit never
downloads; it was not run by the toolkit's tests (no weights there). What it does:

  * loads the model and fuses every LoRA adapter into its base weights (UNet and VAE);
  * encodes with the VAE posterior's mean instead of a sample, so the export is deterministic;
  * bakes the caption's text embedding (the model's fixed prompt for its direction) into the module;
  * runs the one-step SD-Turbo denoising explicitly (x0 = (z - sqrt(1 - a) eps) / sqrt(a) at the
    model's timestep), then the VAE decoder with its skip connections;
  * traces with a batch of 2 (rose-synth sends a pair's two views together) at --height x --width:
    give the size rose-synth will feed, i.e. your images padded to a multiple of 8 (KITTI: 376 x
    1248), or set --max-side and trace at the downscaled size, since a trace may keep shapes; then
    writes the .pt with the extra file rose.json that rose-synth reads:
    {"name", "weather", "multiple_of": 8, "max_side", "input_range": [-1, 1]}.

The traced module takes x [B,3,H,W] in [-1, 1] and returns the translation, same shape and range.
"""

import argparse
import json

import torch

from cyclegan_turbo import CycleGAN_Turbo  # from img2img-turbo's src/


class OneStepTranslator(torch.nn.Module):
    """The CycleGAN-Turbo generator of one direction, deterministic and prompt-free."""

    def __init__(self, model, direction):
        super().__init__()
        self.vae = model.vae if direction == "a2b" else model.vae_b2a
        self.unet = model.unet
        self.direction = direction
        timestep = int(model.timesteps.flatten()[0])
        self.register_buffer("timestep", torch.tensor([timestep], dtype=torch.long))
        alpha = model.sched.alphas_cumprod[timestep].float()
        self.register_buffer("sqrt_alpha", alpha.sqrt())
        self.register_buffer("sqrt_one_minus_alpha", (1 - alpha).sqrt())
        tokens = model.tokenizer(model.caption, max_length=model.tokenizer.model_max_length,
                                 padding="max_length", truncation=True, return_tensors="pt")
        with torch.no_grad():
            embedding = model.text_encoder(tokens.input_ids.to(model.text_encoder.device))[0]
        self.register_buffer("text_embedding", embedding)
        self.scaling = float(self.vae.config.scaling_factor)

    def forward(self, x):
        latent = self.vae.encode(x).latent_dist.mean * self.scaling  # the mean: deterministic
        text = self.text_embedding.expand(x.shape[0], -1, -1)
        noise = self.unet(latent, self.timestep, encoder_hidden_states=text).sample
        denoised = (latent - self.sqrt_one_minus_alpha * noise) / self.sqrt_alpha
        # The decoder reads the encoder's skip activations, as in img2img-turbo's VAE_decode.
        self.vae.decoder.incoming_skip_acts = self.vae.encoder.current_down_blocks
        return self.vae.decode(denoised / self.scaling).sample.clamp(-1, 1)


def fuse_lora(module):
    """Merges peft LoRA adapters into the base weights, so the traced graph has no adapters."""
    if hasattr(module, "fuse_lora"):
        module.fuse_lora()
    for child in module.modules():
        if hasattr(child, "merge") and hasattr(child, "lora_A"):
            child.merge()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", default="day_to_night",
                        help="released model: day_to_night, night_to_day, clear_to_rainy, rainy_to_clear")
    parser.add_argument("--checkpoint", help="your own CycleGAN-Turbo .pkl instead of --model")
    parser.add_argument("--direction", default="a2b", choices=["a2b", "b2a"])
    parser.add_argument("--weather", required=True, help="label of the outputs: night, rain, ...")
    parser.add_argument("--height", type=int, default=376)
    parser.add_argument("--width", type=int, default=1248)
    parser.add_argument("--max-side", type=int, help="rose-synth downscales pairs above this")
    parser.add_argument("--half", action="store_true", help="export in float16 (GPU use)")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    if args.height % 8 or args.width % 8:
        parser.error("--height and --width must be multiples of 8")

    device = "cuda" if torch.cuda.is_available() else "cpu"
    if args.checkpoint:
        model = CycleGAN_Turbo(pretrained_path=args.checkpoint)
    else:
        model = CycleGAN_Turbo(pretrained_name=args.model)
    model.eval().to(device)
    for part in (model.unet, model.vae, getattr(model, "vae_b2a", model.vae)):
        fuse_lora(part)

    translator = OneStepTranslator(model, args.direction).eval().to(device)
    if args.half:
        translator = translator.half()
    example = torch.zeros(2, 3, args.height, args.width, device=device,
                          dtype=torch.float16 if args.half else torch.float32)
    with torch.no_grad():
        traced = torch.jit.trace(translator, example, check_trace=False)
    metadata = {"name": args.checkpoint or args.model, "weather": args.weather, "multiple_of": 8,
                "max_side": args.max_side, "input_range": [-1, 1]}
    traced.save(args.out, _extra_files={"rose.json": json.dumps(metadata)})
    print(f"wrote {args.out}: {metadata}")


if __name__ == "__main__":
    main()
