#pragma once

// A labelled contact sheet of a catalog's renditions: one row per sample, columns clear and each
// output folder (a weather at a severity; a grey cell where a rendition is missing or failed, a
// dark red "unreadable" one where an image cannot be read).

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "rose/catalog/catalog.h"
#include "rose/core/option_table.h"

namespace rose::translate {

// RGB, CV_8UC3. `samples` rows at most (the first ones with renditions), cells `cell_width` wide.
// The messages of images that could not be read go to `problems`.
cv::Mat make_contact_sheet(catalog::Catalog& catalog, int samples = 4, int cell_width = 320,
                           std::vector<std::string>* problems = nullptr);

// What `rose-synth preview` is asked, declared once as an option table (rose/core/option_table.h):
// the command's flags and docs' table come from it.
struct PreviewRequest {
  std::string db, out;
  int samples = 4;
  int cell_width = 320;
  bool force = false;  // replace an earlier picture at `out`
};
const core::OptionTable<PreviewRequest>& preview_request_options();

}  // namespace rose::translate
