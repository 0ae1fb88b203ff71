#pragma once

// OpenCV's semi-global block matching, the paper's SGM baseline.
//
// Parameters (--param key=value), with their defaults:
//   num_disparities  --max-disp rounded up to a multiple of 16, else 192 (narrowed to fit an
//                    image narrower than that)
//   block_size       5
//   p1, p2           8·3·block_size², 32·3·block_size² (OpenCV's recommended smoothness for RGB)
//   disp12_max_diff  1        left-right check tolerance in pixels
//   pre_filter_cap   63
//   uniqueness_ratio 10
//   speckle_window   100      speckle_range 2
//   mode             3way     (sgbm: 5 directions, hh: 8 directions full, 3way: fast 5-direction)
// OpenCV returns CV_16S disparities in 1/16 pixel; values below min disparity (0) are invalid,
// which includes the left border where no match can exist. They become NaN.

#include <memory>

#include "rose/eval/predictor.h"

namespace rose::eval {

std::unique_ptr<Predictor> make_sgbm_predictor(const PredictorOptions& options);

}  // namespace rose::eval
