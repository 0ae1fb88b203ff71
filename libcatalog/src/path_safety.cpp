#include "rose/catalog/path_safety.h"

#include <cstdlib>

#include "rose/catalog/catalog.h"
#include "rose/core/error.h"
#include "rose/core/hashing.h"

namespace rose::catalog {
namespace fs = std::filesystem;

void require_path_component(const std::string& name, const std::string& what) {
  const auto allowed = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '-';
  };
  bool valid = !name.empty() && name.size() <= 64 && name.front() != '.' && name.front() != '-';
  for (const char c : name) valid = valid && allowed(c);
  if (!valid)
    throw core::UsageError(
        what + " '" + name +
        "' is not a plain name (1-64 characters of letters, digits, '.', '_', '-', "
        "not starting with '.' or '-'); it becomes a folder name");
}

void require_output_folder(const fs::path& folder, const std::string& what) {
  const fs::path resolved = resolved_path(folder);
  const auto refuse = [&](const std::string& kind) {
    throw core::UsageError(what + " " + folder.string() + " is " + kind +
                           "; give a folder of its own for the outputs");
  };
  if (resolved == resolved.root_path()) refuse("the root of the file system");
  for (const char* shared : {"/home", "/media", "/mnt", "/opt", "/root", "/srv", "/tmp", "/var"})
    if (resolved == shared) refuse(std::string("the shared folder ") + shared);
  if (const char* home = std::getenv("HOME"); home && *home && resolved == resolved_path(home))
    refuse("the home folder");
  for (const char* system : {"/bin", "/boot", "/dev", "/etc", "/lib", "/lib32", "/lib64", "/libx32",
                             "/proc", "/run", "/sbin", "/sys", "/usr"})
    if (is_within(resolved, system)) refuse(std::string("inside the system folder ") + system);
}

fs::path resolved_path(const fs::path& path) {
  std::error_code ec;
  fs::path resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) resolved = fs::absolute(path).lexically_normal();
  return resolved;
}

bool is_within(const fs::path& path, const fs::path& folder) {
  auto p = path.begin();
  for (auto f = folder.begin(); f != folder.end(); ++f, ++p) {
    if (f->empty() && std::next(f) == folder.end()) break;  // trailing separator
    if (p == path.end() || *p != *f) return false;
  }
  return true;
}

std::string dataset_folder(const std::string& adapter, const fs::path& root) {
  return adapter + "-" +
         core::hash_to_hex(core::hash_bytes(resolved_path(root).generic_string())).substr(0, 8);
}

ProtectedRoots::ProtectedRoots(const std::vector<fs::path>& roots) {
  for (const fs::path& root : roots) roots_.push_back(resolved_path(root));
}

ProtectedRoots ProtectedRoots::of_catalog(const Catalog& catalog) {
  std::vector<fs::path> roots;
  for (const DatasetRecord& dataset : catalog.datasets()) roots.push_back(dataset.root);
  return ProtectedRoots(roots);
}

void ProtectedRoots::check_outside(const fs::path& folder, const std::string& what) const {
  const fs::path resolved = resolved_path(folder);
  for (const fs::path& root : roots_)
    if (is_within(resolved, root))
      throw core::UsageError(what + " " + folder.string() + " lies inside the indexed dataset at " +
                             root.string() + "; outputs must go elsewhere");
}

void ProtectedRoots::check_disjoint(const fs::path& folder, const std::string& what) const {
  check_outside(folder, what);
  const fs::path resolved = resolved_path(folder);
  for (const fs::path& root : roots_)
    if (is_within(root, resolved))
      throw core::UsageError(what + " " + folder.string() + " contains the indexed dataset at " +
                             root.string() + "; outputs must go elsewhere");
}

void ProtectedRoots::check_writable(const fs::path& file) const {
  // A write never goes through a link at the name itself (write_atomically refuses one, a rose
  // export removes and re-creates its own links), so it is not followed here; links in its
  // folders are.
  const fs::path resolved = resolved_path(file.parent_path()) / file.filename();
  for (const fs::path& root : roots_)
    if (is_within(resolved, root))
      throw core::FileError(file, "refusing to write: the path resolves to " + resolved.string() +
                                      ", inside the indexed dataset at " + root.string());
}

}  // namespace rose::catalog
