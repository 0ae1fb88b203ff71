#include "rose/core/error.h"

#include <algorithm>

namespace rose::core {

FileError::FileError(std::filesystem::path path, const std::string& problem)
    : std::runtime_error(path.string() + ": " + problem),
      path_(std::move(path)),
      problem_(problem) {}

std::string stored_problem(const std::string& problem) {
  constexpr std::size_t kMaxStored = 1000;
  return problem.substr(0, std::min(problem.find('\n'), kMaxStored));
}

}  // namespace rose::core
