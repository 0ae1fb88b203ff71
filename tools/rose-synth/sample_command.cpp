#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "rose/core/error.h"
#include "rose/data/street_scene.h"

namespace rose::tools::synth {

void add_sample_command(CLI::App& app, ToolContext& context) {
  struct Options {
    std::string out;
    int frames = 4;
    std::vector<int> size = {1242, 375};  // width, height
    std::uint64_t seed = 1;
    std::string look = "city";
    double texture_scale = 1.0;
    bool varied = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "sample",
      "Render the built-in procedural street scene: a small clear stereo dataset with exact dense "
      "ground truth, written in the KITTI 2015 training layout (index it with --dataset "
      "kitti2015). The same seed always gives identical files. A folder that already holds this "
      "sample is left as it is; a folder that holds anything but a sample is never overwritten.");
  command->add_option("--out", options->out, "Output folder")->required();
  command->add_option("--frames", options->frames, "Number of stereo pairs")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  command->add_option("--size", options->size, "Image size WIDTHxHEIGHT, 16 to 16384 per side")
      ->delimiter('x')
      ->expected(2)
      ->check(CLI::Range(16, 16384))
      ->default_str("1242x375");
  add_seed_option(*command, options->seed, "Scene seed");
  command
      ->add_option("--look", options->look,
                   "city (the sample) or suburb: a second domain with other textures, "
                   "lighting and layout, for adapting to scenes a network did not train on")
      ->check(CLI::IsMember({"city", "suburb"}))
      ->capture_default_str();
  command
      ->add_option("--texture-scale", options->texture_scale,
                   "Size of every texture's grain, relative to the sample's")
      ->check(CLI::Range(0.05, 20.0))
      ->capture_default_str();
  command->add_flag("--varied", options->varied,
                    "Each frame draws its own texture grain (0.5 to 2 times --texture-scale), and "
                    "the city its own sun, light level and colour: a source set that covers more "
                    "than one appearance, for pre-training that must carry over to other scenes");
  command->callback([options, &context] {
    data::StreetSceneOptions scene;
    scene.look = data::street_look_from_name(options->look);
    scene.width = options->size.at(0);
    scene.height = options->size.at(1);
    scene.frames = options->frames;
    scene.seed = options->seed;
    scene.texture_scale = options->texture_scale;
    scene.varied = options->varied;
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
