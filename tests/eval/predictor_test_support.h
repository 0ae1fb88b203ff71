#pragma once

// What the tests of the network predictors share: a checkpoint of a network, a prediction of an
// odd-sized pair, a catalog of the built-in sample, and the total error a benchmark recorded in
// it (to compare two runs that must score alike).

#include <torch/torch.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "rose/eval/predictor.h"

namespace rose::testing {

// Saves `network`'s weights as a toolkit checkpoint of `name` with `config`; returns `path`.
std::filesystem::path write_network_checkpoint(const std::filesystem::path& path,
                                               const std::string& name,
                                               const nlohmann::json& config,
                                               torch::nn::Module& network);

// Predicts a `size` pair of two different images: the map has that size and no NaN.
void expect_every_pixel_predicted(eval::Predictor& predictor, cv::Size size);

// rose-synth sample (2 frames, 96x64) indexed as kitti2015 into FOLDER/c.db; returns the catalog.
std::string index_sample_catalog(const std::filesystem::path& folder);

// The sum of absolute errors over the items of benchmark `name` (checks it has some).
double total_absolute_error(const std::string& catalog, const std::string& name);

}  // namespace rose::testing
