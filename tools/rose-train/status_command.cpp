#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "option_flags.h"
#include "rose/model/module_provenance.h"
#include "rose/train/training_status.h"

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
  auto options = std::make_shared<rose::train::TrainingStatusRequest>();
  CLI::App* command = app.add_subcommand(
      "status",
      "Where a training run stands: step, loss, learning rate, throughput, ETA and "
      "the last validation per weather split.");
  add_option_flags(*command, rose::train::training_status_request_options(), options);
  command->callback([options, &context] {
    const rose::train::TrainingStatus status = rose::train::read_training_status(options->out);
    if (options->json) {
      std::cout << rose::train::to_json(status).dump(2) << '\n';
    } else {
      std::printf("%s (%s): %s, step %d of %d\n", status.name.c_str(), status.step_kind.c_str(),
                  status.state.c_str(), status.step, status.steps);
      std::printf("  loss %.5f  lr %.3g  %.2f samples/s  ETA %s\n", status.loss, status.lr,
                  status.samples_per_s, duration_text(status.eta_s).c_str());
      if (!status.reason.empty())
        std::printf("  %s: %s\n", status.state.c_str(), status.reason.c_str());
      if (status.validation) {
        std::string ran;
        for (const std::string& name : status.validation->modules_run)
          ran += (ran.empty() ? "" : ", ") + name;
        std::printf("  validation at step %d%s:\n", status.validation->step,
                    ran.empty() ? "" : (" (modules run: " + ran + ")").c_str());
        for (const auto& [label, score] : status.validation->splits)
          std::printf("    %-16s EPE %7.3f  Bad 3.0 %6.2f %%  (%d pairs)\n", label.c_str(),
                      score.epe.value_or(NAN), score.bad_3.value_or(NAN), score.pairs);
      }
      if (!status.modules.empty())
        std::printf("  weights: %s\n", model::describe_provenance(status.modules).c_str());
      if (status.ground_truth_depth_renditions > 0)
        std::printf(
            "  inputs: %d renditions made with the ground truth as depth (rose-synth run "
            "--depth gt)\n",
            static_cast<int>(status.ground_truth_depth_renditions));
      if (!status.last_checkpoint.empty())
        std::printf("  checkpoint %s\n", status.last_checkpoint.c_str());
    }
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::train
