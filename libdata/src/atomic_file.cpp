#include "rose/data/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <string>
#include <system_error>

#include "rose/data/error.h"

namespace rose::data {
namespace fs = std::filesystem;

namespace {

// Unique within the process (counter) and across processes (pid), so concurrent writers of the
// same destination never share a temporary file.
fs::path temporary_path_for(const fs::path& destination) {
  static std::atomic<unsigned long> counter{0};
  const std::string name = "." + destination.stem().string() + "." +
                           std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                           std::string(kTemporaryMarker) + destination.extension().string();
  return destination.parent_path() / name;
}

}  // namespace

void write_atomically(const fs::path& destination,
                      const std::function<void(const fs::path&)>& write) {
  if (destination.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(destination.parent_path(), ec);
    if (ec) throw FileError(destination.parent_path(), "cannot create folder: " + ec.message());
  }
  const fs::path temporary = temporary_path_for(destination);
  try {
    write(temporary);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  std::error_code ec;
  fs::rename(temporary, destination, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw FileError(destination, "cannot move the finished file into place: " + ec.message());
  }
}

void write_file_atomically(const fs::path& destination, std::string_view bytes) {
  write_atomically(destination, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw FileError(destination, "write failed (disk full or no permission?)");
  });
}

std::size_t remove_stale_temporaries(const fs::path& folder) {
  std::size_t removed = 0;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return 0;
  for (auto it = fs::recursive_directory_iterator(folder, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_regular_file(ec) &&
        it->path().filename().string().find(kTemporaryMarker) != std::string::npos) {
      if (fs::remove(it->path(), ec)) ++removed;
    }
  }
  return removed;
}

}  // namespace rose::data
