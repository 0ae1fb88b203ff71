#pragma once

// The robustness curves of a report (report.h, RobustnessFamily): which scored split labels are
// severities of one weather or rig corruption, and the physical value of each, from the
// catalog's renditions and the presets' axes (data/weather_presets.h).

#include <vector>

#include "rose/catalog/catalog.h"
#include "rose/eval/report.h"

namespace rose::eval {

// The families with at least two severities scored in some run of `runs`.
std::vector<RobustnessFamily> robustness_families(catalog::Catalog& catalog,
                                                  const std::vector<RunResults>& runs);

}  // namespace rose::eval
