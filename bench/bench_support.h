#pragma once

// What the benchmarks share: `--name value` flags, timing, and test data prepared once and kept
// for later runs.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <string>

namespace rose::bench {

class Flags {
 public:
  Flags(int argc, char** argv) {
    // Every benchmark reads its flags first: from here its lines appear as they are printed,
    // also into a pipe or a file (a table of minutes must not stay silent until its end).
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    for (int i = 1; i + 1 < argc; i += 2) values_[argv[i]] = argv[i + 1];
  }
  int integer(const std::string& name, int fallback) const {
    const auto found = values_.find(name);
    return found == values_.end() ? fallback : std::stoi(found->second);
  }
  std::filesystem::path path(const std::string& name, const std::filesystem::path& fallback) const {
    const auto found = values_.find(name);
    return found == values_.end() ? fallback : std::filesystem::path(found->second);
  }

 private:
  std::map<std::string, std::string> values_;
};

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Runs `prepare` unless `marker` exists (a previous run completed it), then creates `marker`.
inline void prepare_once(const std::filesystem::path& marker,
                         const std::function<void()>& prepare) {
  if (std::filesystem::exists(marker)) return;
  prepare();
  std::filesystem::create_directories(marker.parent_path());
  if (std::FILE* file = std::fopen(marker.c_str(), "w")) std::fclose(file);
}

}  // namespace rose::bench
