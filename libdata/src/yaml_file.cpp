#include "rose/data/yaml_file.h"

#include <set>
#include <vector>

#include "rose/core/error.h"
#include "rose/core/regular_file.h"

namespace rose::data {

namespace fs = std::filesystem;

namespace {

// Far above any manifest, preset, suite or recipe (a few hundred nodes), far below what exhausts
// memory once aliases are expanded into JSON.
constexpr std::size_t kMaxExpandedNodes = 1'000'000;
constexpr std::uintmax_t kMaxYamlBytes = 16u << 20;
// The text of every scalar, aliases expanded: one long string referenced many times is as large
// in JSON as its copies.
constexpr std::uintmax_t kMaxExpandedBytes = 64u << 20;

// Walks the tree as its readers will, aliases expanded, so that a few bytes of aliases cannot
// stand for billions of nodes; and refuses a key given twice in one map (YAML says a mapping's
// keys are unique; yaml-cpp would keep one of them silently).
void check_tree(const fs::path& path, const YAML::Node& root) {
  std::vector<YAML::Node> pending{root};
  std::size_t visited = 0;
  std::uintmax_t text = 0;
  while (!pending.empty()) {
    const YAML::Node node = pending.back();
    pending.pop_back();
    if (++visited > kMaxExpandedNodes)
      throw core::FileError(path, "it expands to more than " + std::to_string(kMaxExpandedNodes) +
                                      " values (through YAML aliases), the limit");
    if (node.IsScalar() && (text += node.Scalar().size()) > kMaxExpandedBytes)
      throw core::FileError(path, "its values expand to more than " +
                                      std::to_string(kMaxExpandedBytes >> 20) +
                                      " MiB of text (through YAML aliases), the limit");
    if (node.IsSequence()) {
      for (const YAML::Node& item : node) pending.push_back(item);
    } else if (node.IsMap()) {
      std::set<std::string> keys;
      for (const auto& entry : node) {
        if (entry.first.IsScalar() && !keys.insert(entry.first.Scalar()).second)
          throw core::FileError(path, "line " + std::to_string(entry.first.Mark().line + 1) +
                                          ": the key '" + entry.first.Scalar() +
                                          "' appears twice in one mapping");
        pending.push_back(entry.first);
        pending.push_back(entry.second);
      }
    }
  }
}

}  // namespace

YAML::Node load_yaml_file(const fs::path& path) {
  if (path.empty()) throw core::UsageError("a YAML file was asked for and an empty path given");
  if (core::regular_file_size(path) > kMaxYamlBytes)
    throw core::FileError(path, "larger than " + std::to_string(kMaxYamlBytes >> 20) +
                                    " MiB, the limit for a YAML file of the toolkit");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    throw core::FileError(path, "cannot open");
  } catch (const YAML::Exception& error) {
    throw core::FileError(path, std::string("malformed YAML: ") + error.what());
  }
  check_tree(path, root);
  return root;
}

YAML::Node load_yaml_map(const fs::path& path, const std::string& what) {
  YAML::Node root = load_yaml_file(path);
  if (!root.IsMap()) throw core::FileError(path, what + " must be a map of key: value");
  return root;
}

std::string yaml_key_text(const fs::path& path, const YAML::Node& key, const std::string& where) {
  if (!key.IsScalar())
    throw core::FileError(path, "'" + where + "' has a key that is not a plain name");
  return key.Scalar();
}

nlohmann::json yaml_as_text_tree(const fs::path& path, const YAML::Node& node,
                                 const std::string& where) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Scalar:
      return node.Scalar();
    case YAML::NodeType::Sequence: {
      nlohmann::json list = nlohmann::json::array();
      for (const YAML::Node& item : node) list.push_back(yaml_as_text_tree(path, item, where));
      return list;
    }
    case YAML::NodeType::Map: {
      nlohmann::json map = nlohmann::json::object();
      for (const auto& entry : node) {
        const std::string key = yaml_key_text(path, entry.first, where);
        map[key] = yaml_as_text_tree(path, entry.second, where.empty() ? key : where + "." + key);
      }
      return map;
    }
  }
  return nullptr;
}

}  // namespace rose::data
