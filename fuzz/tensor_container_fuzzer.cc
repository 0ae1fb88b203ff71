// The checkpoint's container (tensor_container.h) through read_tensor_container: whatever the
// header declares, nothing beyond the file's size is allocated.

#include <cstdlib>
#include <string>

#include "fuzz_input.h"
#include "rose/core/error.h"
#include "rose/data/tensor_container.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = rose::fuzz::write_input("input.ckpt", data, size);
  std::string buffer;
  ROSE_FUZZ_EXPECTING_FILE_ERRORS(rose::data::read_tensor_container(
      path, [&](const rose::data::ContainedTensor& tensor) -> void* {
        if (tensor.bytes > size) std::abort();  // more than the file holds: the bug to find
        buffer.assign(tensor.bytes, '\0');
        return buffer.data();
      }));
  return 0;
}
