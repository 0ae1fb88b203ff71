#pragma once

// What `rose-synth sample` is asked, declared once as an option table (rose/core/option_table.h):
// the command's flags and docs' table come from it.

#include <string>

#include "rose/core/option_table.h"
#include "rose/data/street_scene.h"

namespace rose::data {

struct SampleRequest {
  std::string out;
  StreetSceneOptions scene;  // frames, size, seed, look, texture scale, varied
};
const core::OptionTable<SampleRequest>& sample_request_options();

}  // namespace rose::data
