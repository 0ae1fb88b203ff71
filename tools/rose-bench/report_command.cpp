#include <iostream>
#include <memory>

#include "commands.h"
#include "option_flags.h"
#include "rose/eval/report_request.h"

namespace rose::tools::bench {

void add_report_command(CLI::App& app, ToolContext&) {
  auto request = std::make_shared<eval::ReportRequest>();
  CLI::App* command = app.add_subcommand(
      "report",
      "Write a report of benchmark runs: report.md and table.tex (a paper-style table: rows = "
      "runs, column groups = splits with EPE and Bad 3.0, then memory and time), report.html "
      "(self-contained: charts and best/worst pictures), results.csv and results.json (every "
      "metric, both aggregations).");
  add_option_flags(*command, eval::report_request_options(), request);
  command->callback([request] {
    for (const auto& path : request->write()) std::cout << path.string() << '\n';
  });
}

}  // namespace rose::tools::bench
