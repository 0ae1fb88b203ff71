#include "rose/catalog/index_request.h"

#include "rose/core/common_options.h"
#include "rose/core/text_list.h"
#include "rose/data/dataset_registry.h"

namespace rose::catalog {

IndexOptions IndexRequest::index_options(std::int64_t run_id, std::ostream* progress) const {
  IndexOptions options;
  if (!split.empty()) options.split = split;
  options.jobs = jobs;
  options.progress = quiet ? nullptr : progress;
  options.run_id = run_id;
  return options;
}

const core::OptionTable<IndexRequest>& index_request_options() {
  using Request = IndexRequest;
  static const core::OptionTable<Request> table("rose-synth index", [] {
    core::Option<Request> jobs = core::jobs_option(&Request::jobs);
    jobs.recorded = true;  // an index's record has always held it
    return std::vector<core::Option<Request>>{
        core::catalog_file_option(&Request::db),
        // An unknown name is refused by the registry, which lists the names it knows.
        core::text_option("dataset", &Request::dataset,
                          "Dataset layout: " + core::joined(data::dataset_adapter_names(), ", "))
            .required_option(),
        core::text_option("root", &Request::root, "Dataset root folder").required_option(),
        core::text_option("split", &Request::split, "Index only this split (e.g. training)"),
        std::move(jobs),
        core::quiet_option(&Request::quiet).not_recorded(),
    };
  }());
  return table;
}

nlohmann::json to_json(const IndexReport& report) {
  return {{"scanned", report.scanned},       {"added", report.added},
          {"updated", report.updated},       {"unchanged", report.unchanged},
          {"removed", report.removed},       {"kept", report.kept},
          {"incomplete", report.incomplete}, {"skipped", report.skipped.size()}};
}

}  // namespace rose::catalog
