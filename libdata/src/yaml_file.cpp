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

}  // namespace rose::data
