#pragma once

// A fixed table of factories by name, for the toolkit's plug-in points (dataset adapters, physics
// translators, predictors). An explicit table rather than self-registration: static registrars in
// a static library are dropped by the linker when nothing references their object file.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rose/core/error.h"

namespace rose::core {

template <typename Product, typename... Args>
class NamedRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Product>(Args...)>;

  // `kind` names what is made, in errors: "dataset", "physics translator for weather".
  NamedRegistry(std::string kind, std::map<std::string, Factory> factories)
      : kind_(std::move(kind)), factories_(std::move(factories)) {}

  // In alphabetical order.
  std::vector<std::string> names() const {
    std::vector<std::string> names;
    for (const auto& [name, factory] : factories_) names.push_back(name);
    return names;
  }

  // "a, b, c".
  std::string known() const {
    std::string known;
    for (const auto& [name, factory] : factories_) known += (known.empty() ? "" : ", ") + name;
    return known;
  }

  // nullptr when there is none of that name.
  const Factory* find(const std::string& name) const {
    const auto found = factories_.find(name);
    return found == factories_.end() ? nullptr : &found->second;
  }

  // Throws UsageError listing the known names when `name` is not one of them.
  std::unique_ptr<Product> make(const std::string& name, Args... args) const {
    const Factory* factory = find(name);
    if (!factory) throw UsageError("unknown " + kind_ + " '" + name + "' (known: " + known() + ")");
    return (*factory)(std::forward<Args>(args)...);
  }

 private:
  std::string kind_;
  std::map<std::string, Factory> factories_;
};

}  // namespace rose::core
