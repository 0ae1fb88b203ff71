#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "rose/model/module_provenance.h"
#include "rose/train/trainer.h"

namespace rose::tools::train {

namespace {

std::string duration_text(double seconds) {
  const long total = static_cast<long>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%ldh%02ldm%02lds", total / 3600, (total / 60) % 60, total % 60);
  return text;
}

}  // namespace

void add_status_command(CLI::App& app, ToolContext& context) {
  struct Options {
    std::string out;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "status", "Where a training run stands: step, loss, learning rate, throughput, ETA and "
                "the last validation per weather split.");
  command->add_option("--out", options->out, "The run's output folder")->required();
  command->add_flag("--json", options->json,
                    "One JSON object: step, steps, loss, lr, samples_per_s, eta_s, validation, modules");
  command->callback([options, &context] {
    const nlohmann::json status = rose::train::read_training_status(options->out);
    if (options->json) {
      std::cout << status.dump(2) << '\n';
    } else {
      std::printf("%s (%s): %s, step %d of %d\n", status.value("name", "").c_str(),
                  status.value("step_kind", "").c_str(), status.value("state", "").c_str(),
                  status.value("step", 0), status.value("steps", 0));
      std::printf("  loss %.5f  lr %.3g  %.2f samples/s  ETA %s\n", status.value("loss", 0.0),
                  status.value("lr", 0.0), status.value("samples_per_s", 0.0),
                  duration_text(status.value("eta_s", 0.0)).c_str());
      const nlohmann::json validation = status.value("validation", nlohmann::json::object());
      if (validation.contains("splits")) {
        std::string ran;
        for (const auto& name : validation.value("modules_run", nlohmann::json::array()))
          ran += (ran.empty() ? "" : ", ") + name.get<std::string>();
        std::printf("  validation at step %d%s:\n", validation.value("step", 0),
                    ran.empty() ? "" : (" (modules run: " + ran + ")").c_str());
        for (const auto& [label, score] : validation["splits"].items()) {
          const auto number = [&](const char* key) {
            return score[key].is_number() ? score[key].get<double>() : NAN;
          };
          std::printf("    %-16s EPE %7.3f  Bad 3.0 %6.2f %%  (%d pairs)\n", label.c_str(),
                      number("epe"), number("bad_3"), score.value("pairs", 0));
        }
      }
      if (status.contains("modules"))
        std::printf("  weights: %s\n", model::describe_provenance(status["modules"]).c_str());
      if (status.value("ground_truth_depth_renditions", 0) > 0)
        std::printf("  inputs: %d renditions made with the ground truth as depth (rose-synth run "
                    "--depth gt)\n",
                    status["ground_truth_depth_renditions"].get<int>());
      if (!status.value("last_checkpoint", std::string()).empty())
        std::printf("  checkpoint %s\n", status["last_checkpoint"].get<std::string>().c_str());
    }
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::train
