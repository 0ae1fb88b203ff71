#pragma once

// rose:FILE, the RoSe network in LibTorch (libmodel) with the weights of FILE: a checkpoint saved
// by the released RoSe training scripts ({"model": state_dict, "optimizer", "step", "epoch"}, as
// it is) or a toolkit checkpoint (.ckpt, as rose-train writes them).
//
// Parameters: iters (32, the paper's test iterations), threads (0: all cores), variant
// (paper|released; a released file defaults to released, a .ckpt to what it was trained as), and
// for a released file the network options it cannot tell by itself (corr_levels, corr_radius,
// corr_implementation, slow_fast_gru, ...). What the weights do tell (the foundation model size,
// the context norm, the GRU levels, whether AFEM is there) is read from them. Inputs are padded
// as the official evaluation pads them, normalised as the released code expects (RGB in [0, 1],
// ImageNet mean and std), and the disparity is cropped back exactly.

#include <filesystem>
#include <memory>
#include <ostream>

#include "rose/eval/predictor.h"

namespace rose::eval {

// `log` gets one line saying what the file held and what was inferred.
std::unique_ptr<Predictor> make_rose_predictor(const std::filesystem::path& file,
                                               const PredictorOptions& options, std::ostream* log);

}  // namespace rose::eval
