#include <iostream>

#include "directory_predictor.h"
#include "rose/data/error.h"
#include "rose/eval/predictor.h"
#include "sgbm_predictor.h"
#ifdef ROSE_WITH_TORCH
#include "model/raft_stereo_predictor.h"
#include "model/rose_predictor.h"
#include "torch/torchscript_predictor.h"
#endif

namespace rose::eval {

namespace {

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

std::unique_ptr<Predictor> make_predictor(const std::string& spec, const PredictorOptions& options) {
  if (spec == "sgbm") return make_sgbm_predictor(options);
  if (starts_with(spec, "dir:") && spec.size() > 4)
    return make_directory_predictor(spec.substr(4), options);
#ifdef ROSE_WITH_TORCH
  if (starts_with(spec, "torchscript:") && spec.size() > 12)
    return make_torchscript_predictor(spec.substr(12), options, &std::cerr);
  if (starts_with(spec, "raft-stereo:") && spec.size() > 12)
    return make_raft_stereo_predictor(spec.substr(12), options);
  if (starts_with(spec, "rose:") && spec.size() > 5)
    return make_rose_predictor(spec.substr(5), options, &std::cerr);
#else
  for (const std::string network : {"torchscript:", "raft-stereo:", "rose:"})
    if (starts_with(spec, network))
      throw data::UsageError("predictor " + spec + ": this build has no LibTorch (install "
                             "libtorch-dev and reconfigure)");
#endif
  throw data::UsageError("unknown predictor '" + spec + "' (" + predictor_spec_help() + ")");
}

std::string predictor_spec_help() {
  return "sgbm, dir:PATH, torchscript:FILE.pt, raft-stereo:FILE or rose:FILE (.pth as released, "
         "or a toolkit .ckpt)";
}

}  // namespace rose::eval
