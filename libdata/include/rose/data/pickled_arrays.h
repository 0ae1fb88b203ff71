#pragma once

// Reads the one pickled structure the toolkit meets: a .npy file written by
// `np.save(path, {"key": np.array(...), ...})`, i.e. an object array holding a dict of numeric
// arrays (MS2's calib.npy). The reader implements the subset of the pickle protocol (versions 2-5)
// that NumPy emits for this; it runs no Python code and rejects anything else by name.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rose::data {

struct NumericArray {
  std::vector<long> shape;     // empty for a scalar
  std::vector<double> values;  // C order
};

using NumericArrayDict = std::map<std::string, NumericArray>;

// Throws FileError when the file is not an .npy-wrapped pickle of such a dict.
NumericArrayDict read_pickled_array_dict(const std::filesystem::path& path);
// The same for the bytes of a pickle stream (without the .npy header); `path` names the source.
NumericArrayDict parse_pickled_array_dict(const std::filesystem::path& path,
                                          const std::string& pickle);

}  // namespace rose::data
