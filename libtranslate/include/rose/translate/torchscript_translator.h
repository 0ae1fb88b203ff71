#pragma once

// torchscript:FILE.pt, an exported image-to-image network (CycleGAN-Turbo style, see
// scripts/export_cyclegan_turbo.py) as a weather translator.
//
// Contract: forward(x) with x [B,3,H,W] float RGB in the range of rose.json's "input_range"
// (default [-1, 1]) returns the same shape and range. rose.json:
//   {"name": "day_to_night", "weather": "night", "multiple_of": 8, "max_side": 1024,
//    "input_range": [-1, 1]}
// Each pair is optionally downscaled so that its long side is at most max_side (aspect kept),
// padded by reflection at the bottom and right to a multiple of multiple_of, translated, cropped
// back and scaled back to its exact size. Left and right go through one forward as a batch of 2
// (K pairs, 2K images, with --batch K). With stereo_fuse the right view is fused from the left
// one where the ground truth says both see the same surface (stereo_fuse.h).
//
// Forwards are serialised (one module, LibTorch's own intra-op threads) and seeded from the
// pair's seed, so a network with randomness is deterministic per item. The translator's version
// holds the file's XXH3 hash.

#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "rose/translate/translator.h"

namespace rose::translate {

struct TorchScriptTranslatorOptions {
  std::string device = "auto";      // cpu, cuda, auto
  bool stereo_fuse = false;
  int fuse_blend_px = 4;
  int threads = 0;                  // LibTorch intra-op threads; 0 = all cores
};

struct LoadedTranslator {
  std::unique_ptr<Translator> translator;
  std::string name;                 // rose.json "name", else the file's stem
  std::string weather;              // rose.json "weather", else "translated"
};

// Throws FileError naming the file for one that cannot be loaded or has bad metadata;
// UsageError when the build has no LibTorch. A file without rose.json gets the defaults above and
// a warning on `warnings`.
LoadedTranslator load_torchscript_translator(const std::filesystem::path& file,
                                             const TorchScriptTranslatorOptions& options,
                                             std::ostream* warnings);

}  // namespace rose::translate
