#pragma once

// Writes the byte stream that `np.save(path, {"key": np.array(...)})` produces (an .npy header
// with dtype |O followed by a pickle of a 0-d object array holding the dict), opcode for opcode as
// NumPy emits it for pickle protocols 2, 3 and 4. Used to test the MS2 calib.npy reader without
// Python: the structure mirrors numpy's ndarray.__reduce__ (_reconstruct, (ndarray, (0,), b'b'),
// (1, shape, dtype, is_fortran, data)) and dtype.__reduce__ (dtype, ('f8', False, True),
// (3, '<', None, None, None, -1, -1, 0)).

#include <map>
#include <string>
#include <vector>

namespace rose::testing {

struct TestArray {
  std::vector<long> shape;
  std::vector<double> values;  // C order
  bool big_endian = false;
  bool fortran_order = false;  // values are then stored column-major in the stream
};

std::string numpy_saved_dict(const std::map<std::string, TestArray>& arrays, int protocol = 3);

}  // namespace rose::testing
