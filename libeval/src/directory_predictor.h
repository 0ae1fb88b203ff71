#pragma once

// dir:PATH, the predictions of any external model, precomputed as files.
//
// The prediction for a pair is PATH/<the left image's path relative to its root>, either under the
// same name or with the same stem and .png, .pfm or .npy (the first that exists, in that order).
// PNGs hold disparity x `scale` (--param scale=256, the KITTI convention), 0 = no prediction.

#include <filesystem>
#include <memory>

#include "rose/eval/predictor.h"

namespace rose::eval {

std::unique_ptr<Predictor> make_directory_predictor(const std::filesystem::path& folder,
                                                    const PredictorOptions& options);

}  // namespace rose::eval
