#include "rose/translate/rendition_report.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "rose/catalog/rendition_store.h"
#include "rose/core/error.h"
#include "rose/core/hashing.h"
#include "rose/core/median.h"

namespace rose::translate {
namespace fs = std::filesystem;

SynthesisStatus synthesis_status(catalog::Catalog& catalog) {
  std::map<std::int64_t, catalog::CatalogSample> samples;
  for (catalog::CatalogSample& row :
       catalog.samples({std::nullopt, std::nullopt, std::string("clear"), {}}))
    samples.emplace(row.sample.id, std::move(row));
  SynthesisStatus status;
  status.samples = static_cast<std::int64_t>(samples.size());
  std::map<std::string, std::vector<double>> scores;  // per folder, of its done renditions
  for (const catalog::RenditionRecord& r : catalog::RenditionStore(catalog).all()) {
    const auto sample = samples.find(r.sample_id);
    if (sample == samples.end()) continue;  // a rendition of a sample of another source weather
    const std::string folder = r.folder.empty() ? r.weather : r.folder;
    FolderStatus& counts = status.folders[folder];
    counts.weather = r.weather;
    counts.severity = r.severity;
    if (r.status != catalog::RenditionStatus::kFailed) counts.translator = r.translator;
    if (r.status == catalog::RenditionStatus::kFailed) {
      ++counts.failed;
    } else if (!catalog::made_from_current_files(r.sample_fingerprint, sample->second)) {
      ++counts.stale;  // what rose-bench would not use: the sample's files changed since
    } else if (!catalog::files_on_disk(catalog::recorded_of(r))) {
      ++counts.missing;
    } else if (r.status == catalog::RenditionStatus::kDone) {
      ++counts.done;
      if (r.consistency) scores[folder].push_back(*r.consistency);
    } else if (r.status == catalog::RenditionStatus::kRejected) {
      ++counts.rejected;
    }
  }
  for (auto& [folder, counts] : status.folders) {
    counts.pending = std::max<std::int64_t>(0, status.samples - counts.done - counts.rejected);
    counts.consistency_median = core::median(std::move(scores[folder]));
  }
  return status;
}

nlohmann::json to_json(const SynthesisStatus& status) {
  nlohmann::json renditions = nlohmann::json::object();
  for (const auto& [folder, counts] : status.folders)
    renditions[folder] = {{"weather", counts.weather},
                          {"severity", counts.severity},
                          {"translator", counts.translator},
                          {"done", counts.done},
                          {"failed", counts.failed},
                          {"missing", counts.missing},
                          {"rejected", counts.rejected},
                          {"stale", counts.stale},
                          {"pending", counts.pending},
                          {"consistency_median", counts.consistency_median
                                                     ? nlohmann::json(*counts.consistency_median)
                                                     : nlohmann::json()}};
  return {{"samples", status.samples}, {"renditions", renditions}};
}

std::vector<VerifyProblem> verify_renditions(catalog::Catalog& catalog, std::size_t* checked) {
  std::vector<VerifyProblem> problems;
  std::size_t files = 0;
  for (const catalog::RenditionRecord& r : catalog::RenditionStore(catalog).all()) {
    if (r.status == catalog::RenditionStatus::kFailed) continue;
    for (const auto& [relative, recorded] :
         {std::pair{r.left_path, r.left_hash}, std::pair{r.right_path, r.right_hash}}) {
      const fs::path path = fs::path(r.output_root) / relative;
      ++files;
      std::error_code ec;
      if (!fs::exists(path, ec)) {
        problems.push_back({path.string(), "missing"});
        continue;
      }
      const std::string now = core::hash_to_hex(core::hash_file(path));
      if (now != recorded)
        problems.push_back(
            {path.string(), "checksum differs (recorded " + recorded + ", now " + now + ")"});
    }
  }
  if (checked) *checked = files;
  return problems;
}

}  // namespace rose::translate
