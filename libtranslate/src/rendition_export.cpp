#include "rose/translate/rendition_export.h"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rose/catalog/path_safety.h"
#include "rose/catalog/rendition_store.h"
#include "rose/core/atomic_file.h"
#include "rose/core/common_options.h"
#include "rose/core/error.h"
#include "rose/core/json_text.h"

namespace rose::translate {
namespace fs = std::filesystem;

namespace {

// The fields of a filelist line as the export writes them: separated by a space, a field with a
// space, a tab, a quote or a backslash quoted with backslash escapes.
std::vector<std::string> filelist_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false, escaped = false, any = false;
  for (const char c : line) {
    if (escaped) {
      field.push_back(c);
      escaped = false;
    } else if (quoted && c == '\\') {
      escaped = true;
    } else if (c == '"') {
      quoted = !quoted;
      any = true;
    } else if (c == ' ' && !quoted) {
      if (any || !field.empty()) fields.push_back(field);
      field.clear();
      any = false;
    } else {
      field.push_back(c);
    }
  }
  if (any || !field.empty()) fields.push_back(field);
  return fields;
}

}  // namespace

// What a jsonl or filelist export may replace: an earlier one, by its first line (an object with
// the export's keys; three fields whose first two are rendition files that exist), or an empty
// file (an export of no renditions).
core::OutputKind earlier_export(ExportFormat format) {
  return {"an earlier export of renditions", [format](const std::filesystem::path& path) {
            std::ifstream in(path);
            std::string line;
            if (!std::getline(in, line) && in.eof()) return std::string();  // empty
            bool recognised = false;
            if (format == ExportFormat::kJsonl) {
              const nlohmann::json first = core::parse_json_or_discarded(line);
              recognised = first.is_object() && first.contains("sample_id") &&
                           first.contains("left") && first.contains("clear_left");
            } else {
              const std::vector<std::string> fields = filelist_fields(line);
              std::error_code ec;
              recognised = fields.size() == 3 && std::filesystem::is_regular_file(fields[0], ec) &&
                           std::filesystem::is_regular_file(fields[1], ec);
            }
            return recognised ? std::string() : std::string("another program's file");
          }};
}

std::string export_format_name(ExportFormat format) {
  switch (format) {
    case ExportFormat::kJsonl:
      return "jsonl";
    case ExportFormat::kFilelist:
      return "filelist";
    case ExportFormat::kRose:
      return "rose";
  }
  return "jsonl";
}

ExportFormat export_format_from(const std::string& name) {
  if (name == "jsonl") return ExportFormat::kJsonl;
  if (name == "filelist") return ExportFormat::kFilelist;
  if (name == "rose") return ExportFormat::kRose;
  throw core::UsageError("unknown export format '" + name + "' (jsonl, filelist, rose)");
}

namespace {

// Replaces `link` by a symbolic link to (or a copy of) `target`, unless `link` would resolve into
// an indexed dataset.
void place(const fs::path& target, const fs::path& link, bool copy,
           const catalog::ProtectedRoots& inputs) {
  inputs.check_writable(link);
  fs::create_directories(link.parent_path());
  std::error_code ec;
  fs::remove(link, ec);
  if (copy)
    fs::copy_file(target, link, fs::copy_options::overwrite_existing);
  else
    fs::create_symlink(fs::absolute(target), link);
}

// A path as one filelist field: as it is when it has no space, quote or backslash, else in double
// quotes with '"' and '\\' escaped by a backslash.
std::string filelist_field(const std::string& path) {
  if (path.find_first_of(" \t\"\\") == std::string::npos) return path;
  std::string quoted = "\"";
  for (const char c : path) {
    if (c == '"' || c == '\\') quoted.push_back('\\');
    quoted.push_back(c);
  }
  return quoted + "\"";
}

}  // namespace

std::size_t export_renditions(catalog::Catalog& catalog, ExportFormat format,
                              const fs::path& destination, bool copy_files) {
  std::map<std::int64_t, catalog::CatalogSample> samples;
  for (auto& row : catalog.samples()) samples.emplace(row.sample.id, std::move(row));
  const catalog::ProtectedRoots inputs = catalog::ProtectedRoots::of_catalog(catalog);
  if (format == ExportFormat::kRose)
    inputs.check_disjoint(destination, "--out");
  else
    inputs.check_writable(destination);
  std::ostringstream text;
  std::size_t exported = 0;
  for (const catalog::RenditionRecord& r : catalog::RenditionStore(catalog).all()) {
    if (r.status != catalog::RenditionStatus::kDone) continue;
    const auto found = samples.find(r.sample_id);
    if (found == samples.end()) continue;
    const catalog::CatalogSample& row = found->second;
    if (!catalog::made_from_current_files(r.sample_fingerprint, row))
      continue;  // the files changed since
    const fs::path left = fs::path(r.output_root) / r.left_path;
    const fs::path right = fs::path(r.output_root) / r.right_path;
    const auto& disparity = row.sample.files.disparity;
    const fs::path clear_left = row.root / row.sample.files.left;
    const fs::path clear_right = row.root / row.sample.files.right;
    switch (format) {
      case ExportFormat::kJsonl:
        text << nlohmann::json{{"sample_id", r.sample_id},
                               {"weather", r.weather},
                               {"severity", r.severity},
                               {"split_label", r.split_label},
                               {"depth_source", r.depth_source},
                               {"left", left.string()},
                               {"right", right.string()},
                               {"disparity", disparity
                                                 ? nlohmann::json((row.root / *disparity).string())
                                                 : nlohmann::json()},
                               {"clear_left", clear_left.string()},
                               {"clear_right", clear_right.string()}}
                    .dump()
             << '\n';
        break;
      case ExportFormat::kFilelist:
        text << filelist_field(left.string()) << ' ' << filelist_field(right.string()) << ' '
             << (disparity ? filelist_field((row.root / *disparity).string()) : "-") << '\n';
        break;
      case ExportFormat::kRose: {
        // The clear tree mirrors the renditions' layout: <folder>/<dataset folder>/<path>.
        const fs::path clear =
            destination / "clear" / catalog::dataset_folder(row.sample.dataset, row.root);
        place(clear_left, clear / row.sample.files.left, copy_files, inputs);
        place(clear_right, clear / row.sample.files.right, copy_files, inputs);
        if (disparity) place(row.root / *disparity, clear / *disparity, copy_files, inputs);
        place(left, destination / r.left_path, copy_files, inputs);
        place(right, destination / r.right_path, copy_files, inputs);
        break;
      }
    }
    ++exported;
  }
  if (format != ExportFormat::kRose) core::write_file_atomically(destination, text.str());
  return exported;
}

const core::OptionTable<ExportRequest>& export_request_options() {
  using Request = ExportRequest;
  static const core::OptionTable<Request> table(
      "rose-synth export",
      {
          core::catalog_file_option(&Request::db),
          core::named_option("format", &Request::format, export_format_from, export_format_name,
                             "jsonl, filelist or rose"),
          core::text_option("out", &Request::out, "Output file (jsonl, filelist) or folder (rose)")
              .required_option(),
          core::switch_option("copy", &Request::copy,
                              "rose format: copy files instead of linking them"),
          core::switch_option("force", &Request::force,
                              "jsonl, filelist: replace an earlier export at --out (never another "
                              "file)"),
      });
  return table;
}

}  // namespace rose::translate
