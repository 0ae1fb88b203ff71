#pragma once

// The two names of a weather's renditions: the folder they are written to below the output root
// and the split label rose-bench and rose-train score them under. Both come from here, are
// recorded with each rendition when it is made, and never disagree.

#include <string>

namespace rose::data {

struct RenditionName {
  std::string folder;       // "fog", "fog_s5", "night_turbo"
  std::string split_label;  // "syn-fog", "syn-fog-s5", "syn-night-turbo"
};

// A weather's label is "syn-<weather>"; a stereo-rig corruption, whose name starts with "rig-"
// (docs/rig.md), is labelled by its name alone: "rig-vshift", "rig-vshift-s5".

// Both throw UsageError for a weather name holding '_', the separator of weather and qualifier, so
// that every folder names one (weather, severity or network).

// A physics weather: its name at the preset's default severity, qualified by "s<k>" at another.
RenditionName preset_rendition_name(const std::string& weather, int severity, int default_severity);

// A network translator (no presets, no severities): qualified by the translator's name, which is
// what tells two networks for one weather apart. Throws UsageError for an empty name or one that
// reads as a severity qualifier ("s5"), whose folder a physics weather would share.
RenditionName network_rendition_name(const std::string& weather,
                                     const std::string& translator_name);

}  // namespace rose::data
