#include "rose/eval/predictor_parameters.h"

#include "rose/core/error.h"

namespace rose::eval {

namespace {

using core::OptionTable;

core::Option<NetworkParameters> threads_row() {
  return core::number_option("threads", &NetworkParameters::threads, 0, core::kMaxThreads,
                             "LibTorch's threads; 0: every core");
}

// What rose: and raft-stereo: share.
std::vector<core::Option<NetworkParameters>> network_rows() {
  return {core::number_option(kIterationsParameter, &NetworkParameters::iterations, 1,
                              core::kMaxIterations, "GRU iterations"),
          threads_row(),
          core::number_option(kPaddingParameter, &NetworkParameters::padding, 32, 1024,
                              "Pad the pair to a multiple of this, as the official code pads "
                              "(a multiple of 32)")};
}

}  // namespace

void SgbmParameters::validate() const {
  if (num_disparities % 16 != 0)
    throw core::UsageError("sgbm: num_disparities must be a multiple of 16");
  if (block_size % 2 == 0) throw core::UsageError("sgbm: block_size must be odd");
  if (smoothness_p2() <= smoothness_p1())
    throw core::UsageError("sgbm: parameter p2 " + std::to_string(smoothness_p2()) +
                           " must be greater than p1 (" + std::to_string(smoothness_p1()) + ")");
}

const OptionTable<SgbmParameters>& sgbm_parameter_options() {
  using P = SgbmParameters;
  static const OptionTable<P> table(
      "sgbm",
      {
          core::number_option("num_disparities", &P::num_disparities, 16, 1024,
                              "Search range, a multiple of 16 (without it: --max-disp rounded up "
                              "to 16; narrowed to fit narrow images)"),
          core::number_option("block_size", &P::block_size, 1, 31, "Matched block side, odd"),
          core::optional_number_option("p1", &P::p1, 0, 1 << 20,
                                       "Penalty of a disparity change by 1 between neighbours")
              .showing_default("8·3·block_size²"),
          core::optional_number_option("p2", &P::p2, 1, 1 << 22,
                                       "Penalty of a larger change, above p1")
              .showing_default("32·3·block_size²"),
          core::number_option("disp12_max_diff", &P::disp12_max_diff, -1, 1024,
                              "Left-right check tolerance in pixels (-1: no check)"),
          core::number_option("pre_filter_cap", &P::pre_filter_cap, 1, 1024,
                              "Clip of the prefiltered image derivatives"),
          core::number_option("uniqueness_ratio", &P::uniqueness_ratio, 0, 100,
                              "Margin in percent by which the best match must win"),
          core::number_option("speckle_window", &P::speckle_window, 0, 100000,
                              "Largest speckle removed, in pixels (0: none)"),
          core::number_option("speckle_range", &P::speckle_range, 0, 1024,
                              "Disparity variation within a speckle"),
          core::choice_option("mode", &P::mode, {"sgbm", "hh", "hh4", "3way"},
                              "OpenCV's mode: sgbm (5 directions), hh (8, full), hh4, 3way"),
      });
  return table;
}

const OptionTable<DirectoryParameters>& directory_parameter_options() {
  static const OptionTable<DirectoryParameters> table(
      "dir", {core::positive_option("scale", &DirectoryParameters::scale,
                                    "A 16-bit PNG's value per pixel of disparity")});
  return table;
}

void NetworkParameters::validate() const {
  if (padding % 32 != 0)
    throw core::UsageError("pad " + std::to_string(padding) +
                           ": a multiple of 32 (the networks' stride)");
}

const OptionTable<NetworkParameters>& raft_stereo_parameter_options() {
  static const OptionTable<NetworkParameters> table("raft-stereo", network_rows());
  return table;
}

const OptionTable<NetworkParameters>& rose_parameter_options() {
  static const OptionTable<NetworkParameters> table("rose", [] {
    std::vector<core::Option<NetworkParameters>> rows = network_rows();
    rows.push_back(core::choice_option("variant", &NetworkParameters::variant,
                                       {"", "paper", "released"},
                                       "paper or released equations; empty: the file's"));
    return rows;
  }());
  return table;
}

const OptionTable<NetworkParameters>& torchscript_parameter_options() {
  static const OptionTable<NetworkParameters> table("torchscript", {threads_row()});
  return table;
}

}  // namespace rose::eval
