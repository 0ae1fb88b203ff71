#pragma once

// A labelled contact sheet of a catalog's renditions: one row per sample, columns clear and each
// output folder (a weather at a severity; a grey cell where a rendition is missing or failed, a
// dark red "unreadable" one where an image cannot be read).

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "rose/catalog/catalog.h"

namespace rose::translate {

// RGB, CV_8UC3. `samples` rows at most (the first ones with renditions), cells `cell_width` wide.
// The messages of images that could not be read go to `problems`.
cv::Mat make_contact_sheet(catalog::Catalog& catalog, int samples = 4, int cell_width = 320,
                           std::vector<std::string>* problems = nullptr);

}  // namespace rose::translate
