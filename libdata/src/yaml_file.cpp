#include "rose/data/yaml_file.h"

#include "rose/data/error.h"

namespace rose::data {

YAML::Node load_yaml_file(const std::filesystem::path& path) {
  try {
    return YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    throw FileError(path, "cannot open");
  } catch (const YAML::Exception& error) {
    throw FileError(path, std::string("malformed YAML: ") + error.what());
  }
}

std::string yaml_key_text(const std::filesystem::path& path, const YAML::Node& key,
                          const std::string& where) {
  if (!key.IsScalar()) throw FileError(path, "'" + where + "' has a key that is not a plain name");
  return key.Scalar();
}

}  // namespace rose::data
