// Built instead of src/torch/torchscript_translator.cpp when LibTorch is not configured.

#include "rose/core/error.h"
#include "rose/translate/torchscript_translator.h"

namespace rose::translate {

LoadedTranslator load_torchscript_translator(const std::filesystem::path& file,
                                             const TorchScriptTranslatorOptions&, std::ostream*) {
  throw core::UsageError("--translator torchscript:" + file.string() +
                         ": this build has no LibTorch (install libtorch-dev and reconfigure)");
}

}  // namespace rose::translate
