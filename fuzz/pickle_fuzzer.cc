// The pickle subset of np.save(dict of arrays), of torch.save(state dict) and of the toolkit's
// format 1 checkpoints (LibTorch's attribute holder): the raw stream (the
// seeds) through both readers, and the same stream behind an .npy header of dtype |O through the
// file reader.

#include "fuzz_input.h"
#include "rose/core/error.h"
#include "rose/data/pickled_arrays.h"
#include "rose/data/pickled_tensors.h"

namespace {

std::string object_array_npy_header() {
  std::string dict = "{'descr': '|O', 'fortran_order': False, 'shape': (), }";
  dict.append(128 - 10 - dict.size() - 1, ' ');
  dict += '\n';
  std::string header("\x93NUMPY\x01\x00", 8);
  header += static_cast<char>(dict.size());
  header += '\0';
  return header + dict;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = rose::fuzz::as_string(data, size);
  ROSE_FUZZ_EXPECTING_FILE_ERRORS(rose::data::parse_pickled_array_dict("input.pkl", bytes));
  ROSE_FUZZ_EXPECTING_FILE_ERRORS(rose::data::parse_pickled_contents("data.pkl", bytes));
  static const std::string header = object_array_npy_header();
  const std::string file = header + bytes;
  const auto path = rose::fuzz::write_input(
      "input.npy", reinterpret_cast<const std::uint8_t*>(file.data()), file.size());
  ROSE_FUZZ_EXPECTING_FILE_ERRORS(rose::data::read_pickled_array_dict(path));
  return 0;
}
