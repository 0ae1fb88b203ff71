#include "rose/data/dataset_registry.h"

#include <functional>
#include <map>

#include "adapters/drivingstereo_adapter.h"
#include "adapters/kitti2012_adapter.h"
#include "adapters/kitti2015_adapter.h"
#include "adapters/middlebury2014_adapter.h"
#include "adapters/ms2_adapter.h"
#include "adapters/sceneflow_adapter.h"
#include "rose/data/error.h"

namespace rose::data {

namespace {

using Factory = std::function<std::unique_ptr<DatasetAdapter>()>;

template <typename Adapter>
Factory factory() {
  return [] { return std::make_unique<Adapter>(); };
}

// An explicit table rather than self-registration: static registrars in a static library are
// dropped by the linker when nothing references their object file.
const std::map<std::string, Factory>& registry() {
  static const std::map<std::string, Factory> factories{
      {"drivingstereo", factory<adapters::DrivingStereoAdapter>()},
      {"kitti2012", factory<adapters::Kitti2012Adapter>()},
      {"kitti2015", factory<adapters::Kitti2015Adapter>()},
      {"middlebury2014", factory<adapters::Middlebury2014Adapter>()},
      {"ms2", factory<adapters::Ms2Adapter>()},
      {"sceneflow", factory<adapters::SceneFlowAdapter>()},
  };
  return factories;
}

}  // namespace

std::vector<std::string> dataset_adapter_names() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : registry()) names.push_back(name);
  return names;
}

std::unique_ptr<DatasetAdapter> make_dataset_adapter(const std::string& name) {
  const auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const std::string& candidate : dataset_adapter_names())
      known += (known.empty() ? "" : ", ") + candidate;
    throw UsageError("unknown dataset '" + name + "' (known: " + known + ")");
  }
  return it->second();
}

}  // namespace rose::data
