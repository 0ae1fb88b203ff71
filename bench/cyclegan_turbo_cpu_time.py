#!/usr/bin/env python3
"""CPU seconds per KITTI-size view for a network of CycleGAN-Turbo's size, without its weights.

    /usr/bin/python3 bench/cyclegan_turbo_cpu_time.py [--height 384] [--width 1280] [--threads 0]

CycleGAN-Turbo is SD-Turbo's UNet (SD 2.1's: channels 320/640/1280/1280, two residual blocks per
level, attention heads of 64 channels, linear-projection transformers with self-attention,
cross-attention to a 77 x 1024 text embedding and a GEGLU feed-forward, three residual blocks per
up level) between the SD VAE's encoder and decoder (channels 128/256/512/512, one attention block
in each middle), with 1x1 skip convolutions from encoder to decoder. This builds a stand-in of the
same widths and depths with random weights (same operations, same shapes, so the same cost) and
times one translation of one view in float32, as rose-synth runs it on the CPU, best of --rounds.
It prints the parameter count, so that the stand-in can be checked against the real network's
(UNet 866 M, VAE 84 M).
"""

import argparse
import os
import time

import torch
import torch.nn.functional as F
from torch import nn


def norm(channels):
    return nn.GroupNorm(32, channels, eps=1e-6)


class Residual(nn.Module):
    def __init__(self, inputs, outputs, time_channels=None):
        super().__init__()
        self.norm1, self.conv1 = norm(inputs), nn.Conv2d(inputs, outputs, 3, padding=1)
        self.time = nn.Linear(time_channels, outputs) if time_channels else None
        self.norm2, self.conv2 = norm(outputs), nn.Conv2d(outputs, outputs, 3, padding=1)
        self.shortcut = nn.Conv2d(inputs, outputs, 1) if inputs != outputs else nn.Identity()

    def forward(self, x, time_embedding=None):
        h = self.conv1(F.silu(self.norm1(x)))
        if self.time is not None:
            h = h + self.time(F.silu(time_embedding))[:, :, None, None]
        return self.shortcut(x) + self.conv2(F.silu(self.norm2(h)))


def attention(q, k, v, heads):
    b, n, c = q.shape
    split = lambda t: t.reshape(b, -1, heads, c // heads).transpose(1, 2)
    q, k, v = split(q), split(k), split(v)
    weights = torch.softmax(q @ k.transpose(-1, -2) * (c // heads) ** -0.5, dim=-1)
    return (weights @ v).transpose(1, 2).reshape(b, n, c)


class Transformer(nn.Module):
    """A linear-projection spatial transformer with one block (SD 2.1)."""

    def __init__(self, channels, context_channels=1024):
        super().__init__()
        self.heads = channels // 64
        self.norm, self.proj_in = norm(channels), nn.Linear(channels, channels)
        self.norm1, self.norm2, self.norm3 = (nn.LayerNorm(channels) for _ in range(3))
        self.q1, self.k1, self.v1, self.o1 = (nn.Linear(channels, channels) for _ in range(4))
        self.q2, self.o2 = nn.Linear(channels, channels), nn.Linear(channels, channels)
        self.k2, self.v2 = (nn.Linear(context_channels, channels) for _ in range(2))
        self.geglu, self.ff_out = nn.Linear(channels, 8 * channels), nn.Linear(4 * channels, channels)
        self.proj_out = nn.Linear(channels, channels)

    def forward(self, x, context):
        b, c, h, w = x.shape
        t = self.proj_in(self.norm(x).flatten(2).transpose(1, 2))
        n = self.norm1(t)
        t = t + self.o1(attention(self.q1(n), self.k1(n), self.v1(n), self.heads))
        n = self.norm2(t)
        t = t + self.o2(attention(self.q2(n), self.k2(context), self.v2(context), self.heads))
        value, gate = self.geglu(self.norm3(t)).chunk(2, dim=-1)
        t = t + self.ff_out(value * F.gelu(gate))
        return x + self.proj_out(t).transpose(1, 2).reshape(b, c, h, w)


class UNet(nn.Module):
    def __init__(self, widths=(320, 640, 1280, 1280)):
        super().__init__()
        time_channels = 4 * widths[0]
        self.time = nn.Sequential(nn.Linear(widths[0], time_channels), nn.SiLU(),
                                  nn.Linear(time_channels, time_channels))
        self.conv_in = nn.Conv2d(4, widths[0], 3, padding=1)
        self.down, skips, channels = nn.ModuleList(), [widths[0]], widths[0]
        for level, width in enumerate(widths):
            attend = level < len(widths) - 1
            for _ in range(2):
                self.down.append(nn.ModuleList([Residual(channels, width, time_channels),
                                                Transformer(width) if attend else nn.Identity()]))
                channels = width
                skips.append(channels)
            if level < len(widths) - 1:
                self.down.append(nn.Conv2d(channels, channels, 3, stride=2, padding=1))
                skips.append(channels)
        self.mid = nn.ModuleList([Residual(channels, channels, time_channels),
                                  Transformer(channels), Residual(channels, channels, time_channels)])
        self.up = nn.ModuleList()
        for level, width in reversed(list(enumerate(widths))):
            attend = level < len(widths) - 1
            for _ in range(3):
                self.up.append(nn.ModuleList([Residual(channels + skips.pop(), width, time_channels),
                                              Transformer(width) if attend else nn.Identity()]))
                channels = width
            if level > 0:
                self.up.append(nn.Conv2d(channels, channels, 3, padding=1))  # after a 2x upsample
        self.norm_out, self.conv_out = norm(channels), nn.Conv2d(channels, 4, 3, padding=1)
        self.width0 = widths[0]

    def forward(self, latent, context):
        frequencies = torch.exp(-torch.arange(self.width0 // 2) * (9.21 / (self.width0 // 2)))
        angle = 999.0 * frequencies[None]
        t = self.time(torch.cat([angle.cos(), angle.sin()], dim=1))
        x = self.conv_in(latent)
        skips = [x]
        for block in self.down:
            if isinstance(block, nn.Conv2d):
                x = block(x)
            else:
                x = block[0](x, t)
                x = block[1](x, context) if isinstance(block[1], Transformer) else x
            skips.append(x)
        x = self.mid[2](self.mid[1](self.mid[0](x, t), context), t)
        for block in self.up:
            if isinstance(block, nn.Conv2d):
                x = block(F.interpolate(x, scale_factor=2.0, mode="nearest"))
            else:
                x = block[0](torch.cat([x, skips.pop()], dim=1), t)
                x = block[1](x, context) if isinstance(block[1], Transformer) else x
        return self.conv_out(F.silu(self.norm_out(x)))


class MiddleAttention(nn.Module):
    def __init__(self, channels):
        super().__init__()
        self.norm = norm(channels)
        self.q, self.k, self.v, self.o = (nn.Linear(channels, channels) for _ in range(4))

    def forward(self, x):
        b, c, h, w = x.shape
        t = self.norm(x).flatten(2).transpose(1, 2)
        t = self.o(attention(self.q(t), self.k(t), self.v(t), 1))
        return x + t.transpose(1, 2).reshape(b, c, h, w)


class Autoencoder(nn.Module):
    """The SD VAE with CycleGAN-Turbo's skips: each decoder level adds a 1x1 convolution of the
    activation that entered the encoder level of the same size."""

    def __init__(self, widths=(128, 256, 512, 512)):
        super().__init__()
        self.conv_in = nn.Conv2d(3, widths[0], 3, padding=1)
        self.levels, self.downsamples, channels = nn.ModuleList(), nn.ModuleList(), widths[0]
        inputs = []
        for level, width in enumerate(widths):
            inputs.append(channels)
            self.levels.append(nn.Sequential(Residual(channels, width), Residual(width, width)))
            channels = width
            if level < len(widths) - 1:
                self.downsamples.append(nn.Conv2d(channels, channels, 3, stride=2))
        top = widths[-1]
        self.encoder_mid = nn.Sequential(Residual(top, top), MiddleAttention(top), Residual(top, top))
        self.encoder_out = nn.Sequential(norm(top), nn.SiLU(), nn.Conv2d(top, 8, 3, padding=1))
        self.decoder_in = nn.Conv2d(4, top, 3, padding=1)
        self.decoder_mid = nn.Sequential(Residual(top, top), MiddleAttention(top), Residual(top, top))
        self.skips, self.up_levels, self.upsamples = nn.ModuleList(), nn.ModuleList(), nn.ModuleList()
        channels = top
        for k, width in enumerate(reversed(widths)):
            self.skips.append(nn.Conv2d(list(reversed(inputs))[k], channels, 1, bias=False))
            self.up_levels.append(nn.Sequential(Residual(channels, width), Residual(width, width),
                                                Residual(width, width)))
            channels = width
            if k < len(widths) - 1:
                self.upsamples.append(nn.Conv2d(channels, channels, 3, padding=1))
        self.decoder_out = nn.Sequential(norm(channels), nn.SiLU(), nn.Conv2d(channels, 3, 3, padding=1))

    def encode(self, x):
        x = self.conv_in(x)
        activations = []
        for level, blocks in enumerate(self.levels):
            activations.append(x)
            x = blocks(x)
            if level < len(self.downsamples):
                x = self.downsamples[level](F.pad(x, (0, 1, 0, 1)))
        return self.encoder_out(self.encoder_mid(x))[:, :4], activations

    def decode(self, latent, activations):
        x = self.decoder_mid(self.decoder_in(latent))
        for k, blocks in enumerate(self.up_levels):
            x = blocks(x + self.skips[k](activations[-1 - k]))
            if k < len(self.upsamples):
                x = self.upsamples[k](F.interpolate(x, scale_factor=2.0, mode="nearest"))
        return torch.tanh(self.decoder_out(x))


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--height", type=int, default=384)
    parser.add_argument("--width", type=int, default=1280)
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--threads", type=int, default=0, help="0: every core")
    args = parser.parse_args()
    torch.set_num_threads(args.threads or os.cpu_count() or 1)
    torch.manual_seed(0)
    unet, vae = UNet().eval(), Autoencoder().eval()
    count = lambda m: sum(p.numel() for p in m.parameters()) / 1e6
    print(f"stand-in: UNet {count(unet):.0f} M parameters, VAE {count(vae):.0f} M, "
          f"{torch.get_num_threads()} threads, torch {torch.__version__}")
    x = torch.rand(1, 3, args.height, args.width) * 2 - 1
    context = torch.randn(1, 77, 1024)
    best = {"encoder": float("inf"), "unet": float("inf"), "decoder": float("inf")}
    with torch.no_grad():
        for _ in range(args.rounds):
            start = time.perf_counter()
            latent, activations = vae.encode(x)
            encoded = time.perf_counter()
            noise = unet(latent, context)
            denoised = time.perf_counter()
            out = vae.decode(latent - noise, activations)
            done = time.perf_counter()
            assert out.shape == x.shape, out.shape
            best["encoder"] = min(best["encoder"], encoded - start)
            best["unet"] = min(best["unet"], denoised - encoded)
            best["decoder"] = min(best["decoder"], done - denoised)
    total = sum(best.values())
    print(f"one view at {args.height}x{args.width}, best of {args.rounds}: "
          + ", ".join(f"{k} {v:.1f} s" for k, v in best.items())
          + f"; {total:.1f} s per view, {2 * total:.1f} s per pair")


if __name__ == "__main__":
    main()
