#pragma once

// raft-stereo:FILE, RAFT-Stereo in LibTorch (libmodel) with the weights of FILE: an official
// release file as downloaded (raftstereo-*.pth) or a toolkit checkpoint (.ckpt).
//
// Parameters: iters (32, the paper's test iterations), threads (0: all cores), and for a .pth
// file the official network options when it was trained with others (hidden_dims, n_gru_layers,
// corr_levels, corr_radius, n_downsample, context_norm, corr_implementation reg|alt,
// shared_backbone, slow_fast_gru); a .ckpt carries its own. Inputs are padded as the official
// evaluation pads them (replicate, to a multiple of 32, split between both sides) and the
// disparity (-flow) is cropped back exactly.

#include <filesystem>
#include <memory>

#include "rose/eval/predictor.h"

namespace rose::eval {

std::unique_ptr<Predictor> make_raft_stereo_predictor(const std::filesystem::path& file,
                                                      const PredictorOptions& options);

}  // namespace rose::eval
