// A depth cache file of rose-synth run (OUT/.depth/...pfm) with the hash beside it made to match,
// so that every input reaches the checks of its content: read as the pair's size it declares, it
// is taken or refused, never a crash and never an exception (a cache is only ever a shortcut).

#include <cstdlib>

#include "fuzz_input.h"
#include "rose/core/error.h"
#include "rose/core/hashing.h"
#include "rose/data/disparity_io.h"
#include "rose/translate/depth_cache.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto cache = rose::fuzz::write_input("depth.pfm", data, size);
  const std::string hash = rose::core::hash_to_hex(rose::core::hash_file(cache)) + "\n";
  rose::fuzz::write_input("depth.pfm.xxh3", reinterpret_cast<const std::uint8_t*>(hash.data()),
                          hash.size());
  cv::Size declared(8, 4);
  try {
    declared = rose::data::read_disparity_size(cache);
  } catch (const rose::core::FileError&) {
  }
  const auto read = rose::translate::read_depth_cache(cache, declared);
  if (read && read->size() != declared) std::abort();
  return 0;
}
