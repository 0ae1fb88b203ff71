// Every JSON the toolkit reads from a file or a catalog goes through core::parse_json: export
// descriptions (in the archive and beside it), shard options, a run's status.json, the tensor
// container's header, suites' and recipes' JSON values. Refused as FileError or parsed, never a
// crash; the nesting counter agrees with what the parser took.

#include <cstdlib>

#include "fuzz_input.h"
#include "rose/core/error.h"
#include "rose/core/json_text.h"

namespace {

// The depth of a parsed value, counted on the value.
int depth_of(const nlohmann::json& value) {
  if (!value.is_structured()) return 0;
  int deepest = 0;
  for (const auto& item : value) deepest = std::max(deepest, depth_of(item));
  return deepest + 1;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = rose::fuzz::as_string(data, size);
  try {
    const nlohmann::json value = rose::core::parse_json(text, "input.json", "fuzz");
    if (depth_of(value) > rose::core::kMaxJsonDepth) std::abort();
  } catch (const rose::core::FileError&) {
  }
  const nlohmann::json discarded = rose::core::parse_json_or_discarded(text);
  if (!discarded.is_discarded() && depth_of(discarded) > rose::core::kMaxJsonDepth) std::abort();
  return 0;
}
