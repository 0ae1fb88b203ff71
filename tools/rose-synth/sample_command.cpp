#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "option_flags.h"
#include "rose/core/error.h"
#include "rose/data/sample_request.h"
#include "rose/data/street_scene.h"

namespace rose::tools::synth {

void add_sample_command(CLI::App& app, ToolContext& context) {
  auto options = std::make_shared<data::SampleRequest>();
  CLI::App* command = app.add_subcommand(
      "sample",
      "Render the built-in procedural street scene: a small clear stereo dataset with exact dense "
      "ground truth, written in the KITTI 2015 training layout (index it with --dataset "
      "kitti2015). The same seed always gives identical files. A folder that already holds this "
      "sample is left as it is; a folder that holds anything but a sample is never overwritten.");
  add_option_flags(*command, data::sample_request_options(), options);
  command->callback([options, &context] {
    const data::StreetSceneOptions& scene = options->scene;
    const data::SampleFolderState state = data::street_scene_folder_state(options->out, scene);
    if (state == data::SampleFolderState::kForeign)
      throw core::UsageError("--out " + options->out +
                             " is not empty and is not a rose-synth sample; it is never "
                             "overwritten (choose an empty or new folder)");
    if (state == data::SampleFolderState::kSameSample) {
      std::cout << options->out << " already holds this sample (" << scene.frames << " pairs, "
                << scene.width << "x" << scene.height << ", seed " << scene.seed
                << "); nothing written\n";
      context.exit_code = kExitOk;
      return;
    }
    data::write_street_scene_dataset(options->out, scene);
    // The next command as the README writes it: the catalog beside the sample folder.
    const std::filesystem::path catalog =
        std::filesystem::path(options->out).parent_path() / "catalog.db";
    std::cout << "wrote " << scene.frames << " stereo pairs (" << scene.width << "x" << scene.height
              << ") to " << options->out << " in the KITTI 2015 layout; index them with:\n  "
              << context.program << " index --db " << catalog.string()
              << " --dataset kitti2015 --root " << options->out << '\n';
    context.exit_code = kExitOk;
  });
}

}  // namespace rose::tools::synth
