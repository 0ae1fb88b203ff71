#include "rose/eval/predictor_registry.h"

#include <iostream>

#include "directory_predictor.h"
#include "rose/core/error.h"
#include "rose/core/named_registry.h"
#include "sgbm_predictor.h"
#ifdef ROSE_WITH_TORCH
#include "model/raft_stereo_predictor.h"
#include "model/rose_predictor.h"
#include "torch/torchscript_predictor.h"
#endif

namespace rose::eval {

namespace {

// By the spec's scheme, the part before ':' ("sgbm" has none); each factory gets the rest.
using Registry = core::NamedRegistry<Predictor, const std::string&, const PredictorOptions&>;

const Registry& registry() {
  static const Registry predictors(
      "predictor",
      {
          {"sgbm", [](const std::string&,
                      const PredictorOptions& options) { return make_sgbm_predictor(options); }},
          {"dir",
           [](const std::string& folder, const PredictorOptions& options) {
             return make_directory_predictor(folder, options);
           }},
#ifdef ROSE_WITH_TORCH
          {"torchscript",
           [](const std::string& file, const PredictorOptions& options) {
             return make_torchscript_predictor(file, options, &std::cerr);
           }},
          {"raft-stereo",
           [](const std::string& file, const PredictorOptions& options) {
             return make_raft_stereo_predictor(file, options);
           }},
          {"rose",
           [](const std::string& file, const PredictorOptions& options) {
             return make_rose_predictor(file, options, &std::cerr);
           }},
#endif
      });
  return predictors;
}

}  // namespace

std::unique_ptr<Predictor> make_predictor(const std::string& spec,
                                          const PredictorOptions& options) {
  const std::size_t colon = spec.find(':');
  const std::string scheme = spec.substr(0, colon);
  const std::string argument = colon == std::string::npos ? "" : spec.substr(colon + 1);
  // "sgbm" takes no argument; every other predictor needs one.
  const bool well_formed =
      (scheme == "sgbm") == (colon == std::string::npos) && (scheme == "sgbm" || !argument.empty());
  if (const Registry::Factory* factory = registry().find(scheme); factory && well_formed)
    return (*factory)(argument, options);
#ifndef ROSE_WITH_TORCH
  for (const std::string network : {"torchscript", "raft-stereo", "rose"})
    if (scheme == network)
      throw core::UsageError("predictor " + spec +
                             ": this build has no LibTorch (install "
                             "libtorch-dev and reconfigure)");
#endif
  throw core::UsageError("unknown predictor '" + spec + "' (" + predictor_spec_help() + ")");
}

std::string predictor_spec_help() {
  return "sgbm, dir:PATH, torchscript:FILE.pt (a program: loading it runs its code), "
         "raft-stereo:FILE or rose:FILE (weights, read as data: .pth as released, or a toolkit "
         ".ckpt)";
}

}  // namespace rose::eval
