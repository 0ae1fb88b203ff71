#pragma once

// torchscript:FILE.pt, an exported stereo network.
//
// Contract: forward(left, right) -> disparity, inputs [B,3,H,W] float RGB, output [B,1,H,W] or
// [B,H,W] (a list or tuple of such, as iterative networks return, gives its last element).
// The file's rose.json says how to feed it:
//   {"name": "...", "input_range": [0, 1],        # RGB 0..255 mapped linearly onto this range
//    "mean": [r, g, b], "std": [r, g, b],          # optional, applied after the range
//    "multiple_of": 32,                            # pad bottom/right (replicate) to a multiple
//    "iterations": 32,                             # optional: passed as forward's third argument
//    "disparity_sign": 1}                          # -1 for networks that output -disparity
// Without rose.json: input_range [0, 1], multiple_of 32, no iterations, and a warning.
// Non-finite outputs are treated as no prediction.

#include <filesystem>
#include <memory>
#include <ostream>

#include "rose/eval/predictor.h"

namespace rose::eval {

std::unique_ptr<Predictor> make_torchscript_predictor(const std::filesystem::path& file,
                                                      const PredictorOptions& options,
                                                      std::ostream* warnings);

}  // namespace rose::eval
