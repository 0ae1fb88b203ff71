#pragma once

// Predictors by spec string, in their own target (rose::predictors) because it is the one place
// that knows every predictor, the LibTorch ones included:
//
//   sgbm                      OpenCV StereoSGBM (sgbm_predictor.h lists its parameters)
//   dir:PATH                  precomputed maps at PATH/<left image path> (.png, .pfm or .npy)
//   torchscript:FILE.pt       an exported network, forward(left, right) -> [B,1,H,W]; a program
//   raft-stereo:FILE          RAFT-Stereo (libmodel) with released weights or a .ckpt
//   rose:FILE                 the RoSe network (libmodel) with released weights or a .ckpt

#include <memory>
#include <string>

#include "rose/eval/predictor.h"

namespace rose::eval {

// Throws rose::core::UsageError for an unknown spec or parameter (or a LibTorch predictor in a
// build without LibTorch), FileError for a bad file.
std::unique_ptr<Predictor> make_predictor(const std::string& spec,
                                          const PredictorOptions& options = {});

// The specs make_predictor knows, for --help.
std::string predictor_spec_help();

}  // namespace rose::eval
