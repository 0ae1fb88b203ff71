#pragma once

// Translators by spec string, as predictors are (rose/eval/predictor_registry.h), in their own
// target (rose::translators) because it is the one place that knows every translator, the
// LibTorch one included:
//
//   physics                   the physics translators, one per weather (translator.h)
//   torchscript:FILE.pt       an exported image-to-image network (torchscript_translator.h); a
//                             program: loading it runs its code

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "rose/translate/torchscript_translator.h"
#include "rose/translate/translator.h"

namespace rose::translate {

struct TranslatorRequest {
  // physics: the weathers to make (each must be a physics weather). torchscript: at most one, the
  // label of the network's output; empty takes its rose.json's.
  std::vector<std::string> weathers;
  TorchScriptTranslatorOptions network;  // torchscript only
  std::ostream* warnings = nullptr;      // a network file without rose.json is said here
};

// What a synthesis needs of a translator (synthesis_pipeline.h's SynthesisOptions).
struct TranslatorFactory {
  std::vector<std::string> weathers;
  // A network's name: its renditions have no severity presets and go to <weather>_<name>/.
  // Empty for physics.
  std::optional<std::string> network_name;
  std::size_t preferred_batch = 1;  // pairs per translate_batch() call
  // The translator of one of `weathers`; may be called any number of times (a network is loaded
  // once and shared by what it returns).
  std::function<std::unique_ptr<Translator>(const std::string& weather)> make;
};

// Throws rose::core::UsageError for an unknown spec or weather, options that do not fit the
// translator, or torchscript in a build without LibTorch; FileError for a network file that
// cannot be loaded.
TranslatorFactory make_translator_factory(const std::string& spec,
                                          const TranslatorRequest& request);

// The specs make_translator_factory knows, for --help.
std::string translator_spec_help();

}  // namespace rose::translate
