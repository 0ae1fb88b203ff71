#pragma once

// Helpers shared by the fuzz targets: the current input as a file, for readers that only take
// paths, and the one exception a parser may throw for bad input.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace rose::fuzz {

// A private folder under $TMPDIR (mkdtemp), removed when the process exits normally.
class InputFolder {
 public:
  InputFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "rose-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) std::abort();
    path_ = pattern;
  }
  ~InputFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  InputFolder(const InputFolder&) = delete;
  InputFolder& operator=(const InputFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Writes the input to <private folder>/<name> (overwriting the previous one) and returns its path.
inline std::filesystem::path write_input(const std::string& name, const std::uint8_t* data,
                                         std::size_t size) {
  static InputFolder folder;
  const std::filesystem::path path = folder.path() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();
  return path;
}

inline std::string as_string(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace rose::fuzz

// Runs `body`; a rose::core::FileError is the expected answer to bad input, and anything else (an
// std::invalid_argument from a stray std::stoi, std::bad_alloc, a YAML exception) escapes and
// aborts, which libFuzzer reports as a crash.
#define ROSE_FUZZ_EXPECTING_FILE_ERRORS(body) \
  try {                                       \
    body;                                     \
  } catch (const rose::core::FileError&) {    \
  }
