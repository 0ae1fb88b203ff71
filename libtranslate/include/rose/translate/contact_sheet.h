#pragma once

// A labelled contact sheet of a catalog's renditions: one row per sample, columns clear and each
// weather (a grey cell where a rendition is missing or failed).

#include <opencv2/core.hpp>

#include "rose/data/catalog.h"

namespace rose::translate {

// RGB, CV_8UC3. `samples` rows at most (the first ones with renditions), cells `cell_width` wide.
cv::Mat make_contact_sheet(data::Catalog& catalog, int samples = 4, int cell_width = 320);

}  // namespace rose::translate
