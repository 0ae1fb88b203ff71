#pragma once

// torchscript:FILE.pt, an exported image-to-image network (CycleGAN-Turbo style, see
// scripts/export_cyclegan_turbo.py) as a weather translator.
//
// Contract: forward(x) with x [B,3,H,W] float RGB in the range of rose.json's "input_range"
// (default [-1, 1]) returns the same shape and range. rose.json:
//   {"name": "day_to_night", "weather": "night", "multiple_of": 64, "max_side": 1024,
//    "input_range": [-1, 1], "deterministic": true}
// Each pair is optionally downscaled so that its long side is at most max_side (aspect kept),
// padded by reflection at the bottom and right to a multiple of multiple_of, translated, cropped
// back and scaled back to its exact size. With stereo_fuse the right view is fused from the left
// one where the ground truth says both see the same surface (stereo_fuse.h).
//
// Images per forward follow the device: on the CPU one view per forward (a batch is slower per
// image there: bench/translator_throughput), on CUDA every view of a translate_batch call in one
// forward; images_per_forward overrides it (rose-synth run --batch K: 2K). Forwards are serialised
// (one module, LibTorch's own intra-op threads). Each forward is seeded from its pair's seed and
// holds one pair's views only, unless rose.json says the network is deterministic: so a network
// with randomness gives every pair the same bytes however the pairs were batched. The
// translator's version holds the file's XXH3 hash (and, for a network with randomness, whether
// its views went through one forward each).

#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "rose/translate/translator.h"

namespace rose::translate {

struct TorchScriptTranslatorOptions {
  std::string device = "auto";  // cpu, cuda, auto
  bool stereo_fuse = false;
  int fuse_blend_px = 4;
  int threads = 0;                 // LibTorch intra-op threads; 0 = all cores
  int images_per_forward = 0;      // 0: by device (above)
  double forward_limit_s = 600.0;  // a forward that runs longer fails the pair, and the file
                                   // is not run again (it is a program; 0: no limit)
};

struct LoadedTranslator {
  std::unique_ptr<Translator> translator;
  std::string name;                 // rose.json "name", else the file's stem
  std::string weather;              // rose.json "weather", else "translated"
  std::size_t preferred_batch = 1;  // pairs per translate_batch call: 1 on the CPU, 4 on CUDA
};

// Throws FileError naming the file for one that cannot be loaded or has bad metadata;
// UsageError when the build has no LibTorch. A file without rose.json gets the defaults above and
// a warning on `warnings`.
LoadedTranslator load_torchscript_translator(const std::filesystem::path& file,
                                             const TorchScriptTranslatorOptions& options,
                                             std::ostream* warnings);

}  // namespace rose::translate
