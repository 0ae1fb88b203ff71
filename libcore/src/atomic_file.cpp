#include "rose/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "rose/core/error.h"
#include "rose/core/output_file.h"
#include "rose/core/process_liveness.h"

namespace rose::core {
namespace fs = std::filesystem;

namespace {

// Unique within the process (counter) and across processes (pid), so concurrent writers of the
// same destination never share a temporary file.
fs::path temporary_path_for(const fs::path& destination) {
  static std::atomic<unsigned long> counter{0};
  const std::string name = "." + destination.stem().string() + "." + std::to_string(::getpid()) +
                           "-" + std::to_string(counter++) + std::string(kTemporaryMarker) +
                           destination.extension().string();
  return destination.parent_path() / name;
}

// fsync of a file or a folder, so that a rename is not made durable before the data it names.
void sync_path(const fs::path& path, bool folder) {
  const int fd = ::open(path.c_str(), folder ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) throw FileError(path, std::string("cannot open to flush: ") + std::strerror(errno));
  const int result = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (result != 0 && error != EINVAL)  // EINVAL: the file system cannot sync (e.g. a pipe)
    throw FileError(path, std::string("cannot flush to disk: ") + std::strerror(error));
}

// The writer's process id in a temporary file name ".<stem>.<pid>-<n>.rose-tmp<ext>", 0 if none.
long writer_process(const std::string& name) {
  const auto marker = name.find(kTemporaryMarker);
  if (marker == std::string::npos) return 0;
  const auto dash = name.rfind('-', marker);
  const auto dot = dash == std::string::npos ? std::string::npos : name.rfind('.', dash);
  if (dot == std::string::npos) return 0;
  const std::string digits = name.substr(dot + 1, dash - dot - 1);
  if (digits.empty() || digits.size() > 9 ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    return 0;
  return std::stol(digits);
}

}  // namespace

void write_atomically(const fs::path& destination,
                      const std::function<void(const fs::path&)>& write) {
  // Before the work, and again before the rename, which would replace a link, a device or a FIFO
  // put there meanwhile.
  require_renamable_destination(destination);
  if (destination.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(destination.parent_path(), ec);
    if (ec) throw FileError(destination.parent_path(), "cannot create folder: " + ec.message());
  }
  const fs::path temporary = temporary_path_for(destination);
  try {
    write(temporary);
    sync_path(temporary, false);
    require_renamable_destination(destination);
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
  sync_path(destination.has_parent_path() ? destination.parent_path() : fs::path("."), true);
}

void write_file_atomically(const fs::path& destination, std::string_view bytes) {
  write_atomically(destination, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out)
      throw FileError(destination, std::string("cannot write: ") + std::strerror(errno) +
                                       " (a full disk, a file size limit or no permission)");
  });
}

std::size_t remove_stale_temporaries(const fs::path& folder) {
  std::size_t removed = 0;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return 0;
  for (auto it = fs::recursive_directory_iterator(folder, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.find(kTemporaryMarker) == std::string::npos || !it->is_regular_file(ec)) continue;
    // Another run may be writing into the same folder right now: leave its files alone.
    if (process_exists(writer_process(name))) continue;
    if (fs::remove(it->path(), ec)) ++removed;
  }
  return removed;
}

}  // namespace rose::core
