#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "option_flags.h"
#include "rose/eval/metrics.h"
#include "rose/eval/metrics_request.h"
#include "rose/eval/pair_metrics.h"

namespace rose::tools::bench {

void add_metrics_command(CLI::App& app, ToolContext&) {
  auto options = std::make_shared<eval::MetricsRequest>();
  CLI::App* command = app.add_subcommand(
      "metrics",
      "Score one predicted disparity map against its ground truth (PNG x scale, PFM or NPY): EPE, "
      "Bad 0.5-5, D1 and density as the KITTI devkit defines them. Holes in the prediction are "
      "filled by the devkit's background interpolation unless --no-interpolate; 'est' repeats the "
      "metrics over the predicted pixels only.");
  add_option_flags(*command, eval::metrics_request_options(), options);
  command->callback([options] {
    const nlohmann::json json = eval::pair_metrics_json(options->score(), options->scoring());
    if (options->json) {
      std::cout << json.dump() << '\n';
      return;
    }
    std::cout << "scored " << json["valid"] << " pixels"
              << (options->no_interpolate ? "" : " (holes filled by background interpolation)")
              << "\n";
    std::printf("%-8s %10s %10s\n", "metric", "all", "est");
    for (const std::string& name : eval::error_metric_names())
      std::printf("%-8s %10s %10s\n", name.c_str(), json[name].dump().c_str(),
                  json["est"][name].dump().c_str());
    std::printf("%-8s %10s\n", "density", json["density"].dump().c_str());
  });
}

}  // namespace rose::tools::bench
