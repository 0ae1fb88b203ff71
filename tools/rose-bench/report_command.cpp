#include <iostream>
#include <memory>

#include "commands.h"
#include "rose/catalog/path_safety.h"
#include "rose/core/error.h"
#include "rose/eval/report.h"

namespace rose::tools::bench {

void add_report_command(CLI::App& app, ToolContext&) {
  struct Options {
    std::vector<std::string> runs, format = {"md", "html", "csv", "tex", "json"};
    std::string db, out, aggregation = "image-mean", region = "all";
    std::vector<std::string> published;
    bool no_panels = false, mixed_protocols = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "report",
      "Write a report of benchmark runs: report.md and table.tex (a paper-style table: rows = "
      "runs, column groups = splits with EPE and Bad 3.0, then memory and time), report.html "
      "(self-contained: charts and best/worst pictures), results.csv and results.json (every "
      "metric, both aggregations).");
  command->add_option("--db", options->db, "Catalog file")->required();
  add_list_option(*command, "--runs", options->runs,
                  "Comma-separated benchmark names, in row order")
      ->required();
  command->add_option("--out", options->out, "Output folder")->required();
  add_list_option(*command, "--format", options->format,
                  "Comma-separated: md, html, csv, tex, json")
      ->check(CLI::IsMember({"md", "html", "csv", "tex", "json"}))
      ->capture_default_str();
  command
      ->add_option("--aggregation", options->aggregation,
                   "Tables show image-mean (mean of per-image values, the RoSe convention) or "
                   "pixel-weighted (the KITTI 2015 devkit)")
      ->check(CLI::IsMember({"image-mean", "pixel-weighted"}))
      ->capture_default_str();
  command->add_option("--region", options->region, "all, noc, occ, fg, bg, noc-fg or noc-bg")
      ->capture_default_str();
  command->add_option("--published", options->published,
                      "Comparison rows from manifests/published (name or file; repeatable)");
  command->add_flag("--no-panels", options->no_panels, "No pictures in report.html");
  command->add_flag("--mixed-protocols", options->mixed_protocols,
                    "Put runs scored under different protocols (disparity cap, iterations, "
                    "padding, resolution) in one table, each run's printed; refused otherwise");
  command->callback([options] {
    eval::ReportOptions report;
    require_distinct(options->runs, "--runs");
    report.runs = options->runs;
    report.output_folder = options->out;
    require_distinct(options->format, "--format");
    report.formats = options->format;
    report.aggregation = *eval::aggregation_from_name(options->aggregation);
    const auto region = eval::region_from_name(options->region);
    if (!region) throw core::UsageError("--region '" + options->region + "' is not a region");
    report.region = *region;
    for (const std::string& name : options->published)
      report.published.push_back(eval::load_published_table(eval::find_published_table(name)));
    report.panels = !options->no_panels;
    report.mixed_protocols = options->mixed_protocols;
    const auto catalog = open_catalog_to_read(options->db);
    catalog::ProtectedRoots::of_catalog(*catalog).check_disjoint(options->out, "--out");
    for (const auto& path : eval::write_report(*catalog, report))
      std::cout << path.string() << '\n';
  });
}

}  // namespace rose::tools::bench
