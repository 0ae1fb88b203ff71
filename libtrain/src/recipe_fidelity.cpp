#include "rose/train/recipe_fidelity.h"

#include <cmath>
#include <optional>
#include <sstream>

#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "rose/data/yaml_file.h"

namespace rose::train {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The text as a number when the whole of it is one ("2.0e-5"), else none.
std::optional<double> whole_number(const std::string& text) {
  try {
    std::size_t used = 0;
    const double number = std::stod(text, &used);
    if (used == text.size()) return number;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// A value as the table prints it: numbers as the shortest text that reads back, lists in [].
std::string as_text(const json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_array()) {
    std::string text = "[";
    for (const json& element : value) text += (text.size() > 1 ? ", " : "") + as_text(element);
    return text + "]";
  }
  if (value.is_object()) {  // {vkitti2: 2}
    std::string text = "{";
    for (const auto& [key, element] : value.items())
      text += (text.size() > 1 ? ", " : "") + key + ": " + as_text(element);
    return text + "}";
  }
  if (value.is_number_float()) {
    std::ostringstream out;
    out << value.get<double>();
    return out.str();
  }
  return value.dump();
}

// Whether the recipe's value is the one the table gives as text (numbers by value: "2.0e-5"
// is 2e-05; lists element by element).
bool same_value(const json& value, const json& stated) {
  if (stated.is_array()) {
    if (!value.is_array() || value.size() != stated.size()) return false;
    for (std::size_t i = 0; i < stated.size(); ++i)
      if (!same_value(value[i], stated[i])) return false;
    return true;
  }
  const std::string text = stated.is_string() ? stated.get<std::string>() : stated.dump();
  if (value.is_number()) {
    const std::optional<double> number = whole_number(text);
    const double mine = value.get<double>();
    return number && std::abs(*number - mine) <= 1e-12 * std::max(1.0, std::abs(mine));
  }
  return as_text(value) == text;
}

// The resolved recipe's value at a dotted key; null where it has none (a network from its start).
const json* value_at(const json& resolved, const std::string& key) {
  const json* node = &resolved;
  std::stringstream parts(key);
  for (std::string part; std::getline(parts, part, '.');) {
    if (!node->is_object() || !node->contains(part)) return nullptr;
    node = &(*node)[part];
  }
  return node;
}

// A stated value as the recipe's are printed: "2.0e-4" as 0.0002.
std::string text_of(const json& entry, const char* key) {
  if (!entry.contains(key) || entry[key].is_null()) return "";
  const auto printed = [](const std::string& text) {
    const std::optional<double> number = whole_number(text);
    return number ? as_text(json(*number)) : text;
  };
  const json& stated = entry[key];
  if (!stated.is_array()) return printed(as_text(stated));
  std::string text = "[";
  for (const json& element : stated)
    text += (text.size() > 1 ? ", " : "") + printed(as_text(element));
  return text + "]";
}

}  // namespace

fs::path default_fidelity_table() {
  return data::default_manifest_folder() / "train" / "sources" / "fidelity.yaml";
}

std::vector<FidelityRow> describe_recipe(const TrainingRecipe& recipe, const fs::path& table) {
  const json tree =
      data::yaml_as_text_tree(table, data::load_yaml_map(table, "a fidelity table"), "");
  const std::string step =
      recipe.step == TrainingStep::kPhotometric ? "self" : training_step_name(recipe.step);
  if (!tree.contains(step) || !tree[step].is_object())
    throw core::FileError(table, "no rows for the " + step + " step");
  const json resolved = recipe.to_json();
  const json defaults = TrainingRecipe{}.to_json();
  std::vector<FidelityRow> rows;
  for (const auto& [key, entry] : tree[step].items()) {
    if (!entry.is_object()) throw core::FileError(table, step + "." + key + ": a map");
    for (const auto& [field, unused] : entry.items())
      if (field != "paper" && field != "paper_source" && field != "released" &&
          field != "released_source" && field != "toolkit" && field != "released_gap")
        throw core::FileError(table, step + "." + key + ": unknown field '" + field + "'");
    const bool network = key.rfind("network.", 0) == 0;
    if (!network && !value_at(defaults, key))
      throw core::FileError(table, step + "." + key + ": no recipe has this key");
    FidelityRow row;
    row.key = key;
    row.paper = text_of(entry, "paper");
    row.paper_source = text_of(entry, "paper_source");
    row.released = text_of(entry, "released");
    row.released_source = text_of(entry, "released_source");
    row.toolkit = text_of(entry, "toolkit");
    row.released_gap = text_of(entry, "released_gap");
    const json* value = value_at(resolved, key);
    if (!value) {
      row.recipe = "(from init)";
    } else {
      row.recipe = as_text(*value);
      const bool paper = entry.contains("paper") && same_value(*value, entry["paper"]);
      const bool released = entry.contains("released") && same_value(*value, entry["released"]);
      if (paper && released)
        row.follows = "paper and released";
      else if (paper)
        row.follows = "paper";
      else if (released)
        row.follows = "released";
      else if (entry.contains("paper") || entry.contains("released"))
        row.follows = "neither";
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string fidelity_markdown(const std::string& name, const std::vector<FidelityRow>& rows) {
  std::ostringstream out;
  out << "## " << name << "\n\n"
      << "| key | recipe | paper | released | follows |\n|---|---|---|---|---|\n";
  const auto cell = [](const std::string& value, const std::string& source) {
    if (value.empty()) return std::string("silent");
    return source.empty() ? value : value + " (" + source + ")";
  };
  for (const FidelityRow& row : rows) {
    std::string follows = row.follows.empty() ? "-" : row.follows;
    if (row.follows == "neither" && !row.toolkit.empty()) follows += ": " + row.toolkit;
    if (!row.released_gap.empty()) follows += " (released: " + row.released_gap + ")";
    out << "| `" << row.key << "` | " << row.recipe << " | " << cell(row.paper, row.paper_source)
        << " | " << cell(row.released, row.released_source) << " | " << follows << " |\n";
  }
  return out.str();
}

std::string RecipeDescriptionRequest::markdown() const {
  const TrainingRecipe recipe = load_training_recipe(manifest, overrides, /*for_running=*/false);
  return fidelity_markdown(
      recipe.name,
      describe_recipe(recipe, table.empty() ? default_fidelity_table() : fs::path(table)));
}

const core::OptionTable<RecipeDescriptionRequest>& recipe_description_request_options() {
  using Request = RecipeDescriptionRequest;
  static const core::OptionTable<Request> table(
      "rose-train describe",
      {
          recipe_manifest_option(&Request::manifest),
          recipe_overrides_option(&Request::overrides),
          core::text_option("table", &Request::table,
                            "Another fidelity table (default: manifests/train/sources/"
                            "fidelity.yaml)")
              .value_shown_as("FILE"),
      });
  return table;
}

}  // namespace rose::train
