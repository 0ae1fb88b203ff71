#include "adapters/adapter_support.h"

#include <algorithm>

#include "rose/core/error.h"

namespace rose::data::adapters {
namespace fs = std::filesystem;

void throw_unreadable(const fs::path& folder, const std::error_code& ec) {
  throw core::UnreadableError(folder, "cannot read this folder (" + ec.message() + ")");
}

FolderListing::FolderListing(const fs::path& folder) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) {
    if (ec) throw_unreadable(folder, ec);  // e.g. a parent folder that cannot be searched
    return;                                // an optional folder of the layout
  }
  // Every entry, whatever it is: a name of the layout that is a folder, a FIFO or a device is
  // the sample's file all the same, and its reader refuses it by name (core/regular_file.h), so
  // the sample is reported, never indexed as if the file were absent.
  auto it = fs::directory_iterator(folder, ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec))
    names_.insert(it->path().filename().string());
  if (ec) throw_unreadable(folder, ec);
}

std::vector<std::string> FolderListing::sorted(const std::vector<std::string>& extensions) const {
  std::vector<std::string> names;
  for (const std::string& name : names_) {
    const std::string extension = fs::path(name).extension().string();
    if (extensions.empty() ||
        std::find(extensions.begin(), extensions.end(), extension) != extensions.end())
      names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string relative_path(const fs::path& path, const fs::path& root) {
  return path.lexically_relative(root).generic_string();
}

std::optional<std::string> if_listed(const FolderListing& listing, const std::string& folder,
                                     const std::string& name) {
  if (!listing.contains(name)) return std::nullopt;
  return folder.empty() ? name : folder + "/" + name;
}

void throw_not_layout(const fs::path& root, const std::string& dataset,
                      const std::string& expected) {
  throw core::FileError(root, "not a " + dataset + " layout: " + expected);
}

bool folder_exists(const fs::path& path) {
  std::error_code ec;
  const bool exists = fs::is_directory(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    throw_unreadable(path, ec);
  return exists;
}

std::string stem_of(const std::string& name) { return fs::path(name).stem().string(); }

}  // namespace rose::data::adapters
