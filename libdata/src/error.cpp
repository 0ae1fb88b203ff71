#include "rose/data/error.h"

namespace rose::data {

FileError::FileError(std::filesystem::path path, const std::string& problem)
    : std::runtime_error(path.string() + ": " + problem),
      path_(std::move(path)),
      problem_(problem) {}

}  // namespace rose::data
