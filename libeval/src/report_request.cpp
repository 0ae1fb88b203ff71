#include "rose/eval/report_request.h"

#include <stdexcept>

#include "rose/catalog/path_safety.h"
#include "rose/core/common_options.h"
#include "rose/core/error.h"
#include "rose/core/setting_text.h"
#include "rose/core/text_list.h"

namespace rose::eval {

namespace {

Aggregation aggregation_named(const std::string& name) {
  if (const std::optional<Aggregation> aggregation = aggregation_from_name(name))
    return *aggregation;
  throw std::invalid_argument("must be image-mean or pixel-weighted, not '" + name + "'");
}

// "all, noc, occ, ...": the regions a pair is scored on.
std::string region_names() {
  std::vector<std::string> names;
  for (int i = 0; i < catalog::kRegionCount; ++i)
    names.push_back(catalog::region_name(static_cast<Region>(i)));
  return core::joined(names, ", ");
}

Region region_named(const std::string& name) {
  if (const std::optional<Region> region = catalog::region_from_name(name)) return *region;
  throw std::invalid_argument("'" + name + "' is not a region (" + region_names() + ")");
}

}  // namespace

ReportOptions ReportRequest::report_options() const {
  core::require_distinct(runs, "--runs");
  core::require_distinct(formats, "--format");
  require_report_formats(formats);
  ReportOptions options;
  options.runs = runs;
  options.output_folder = out;
  options.formats = formats;
  options.aggregation = aggregation;
  options.region = region;
  for (const std::string& name : published)
    options.published.push_back(load_published_table(find_published_table(name)));
  options.panels = !no_panels;
  options.mixed_protocols = mixed_protocols;
  return options;
}

std::vector<std::filesystem::path> ReportRequest::write() const {
  const ReportOptions report = report_options();
  const std::unique_ptr<catalog::Catalog> catalog = catalog::Catalog::open_to_read(db);
  catalog::ProtectedRoots::of_catalog(*catalog).check_disjoint(out, "--out");
  return write_report(*catalog, report);
}

const core::OptionTable<ReportRequest>& report_request_options() {
  using Request = ReportRequest;
  static const core::OptionTable<Request> table(
      "rose-bench report",
      {
          core::catalog_file_option(&Request::db),
          core::list_option("runs", &Request::runs, "Comma-separated benchmark names, in row order")
              .required_option(),
          core::text_option("out", &Request::out, "Output folder").required_option(),
          core::list_option("format", &Request::formats,
                            "Comma-separated: " + core::joined(report_formats(), ", ")),
          core::named_option("aggregation", &Request::aggregation, aggregation_named,
                             aggregation_name,
                             "Tables show image-mean (mean of per-image values, the RoSe "
                             "convention) or pixel-weighted (the KITTI 2015 devkit)"),
          core::named_option("region", &Request::region, region_named, catalog::region_name,
                             "The region the tables show: " + region_names()),
          core::repeated_option("published", &Request::published,
                                "Comparison rows from manifests/published (name or file; "
                                "repeatable)"),
          core::switch_option("no_panels", &Request::no_panels, "No pictures in report.html"),
          core::switch_option("mixed_protocols", &Request::mixed_protocols,
                              "Put runs scored under different protocols (disparity cap, "
                              "iterations, padding, resolution) in one table, each run's "
                              "printed; refused otherwise"),
      });
  return table;
}

}  // namespace rose::eval
