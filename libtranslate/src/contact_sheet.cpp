#include "rose/translate/contact_sheet.h"

#include <map>
#include <opencv2/imgproc.hpp>
#include <set>

#include "rose/catalog/rendition_store.h"
#include "rose/core/common_options.h"
#include "rose/data/image_io.h"

namespace rose::translate {
namespace fs = std::filesystem;

namespace {

constexpr int kLabelHeight = 22;

cv::Mat fit(const cv::Mat& image, cv::Size cell) {
  cv::Mat rgb = image;
  if (rgb.depth() == CV_16U) rgb.convertTo(rgb, CV_8U, 1.0 / 257.0);
  if (rgb.channels() == 1) cv::cvtColor(rgb, rgb, cv::COLOR_GRAY2RGB);
  cv::Mat resized;
  cv::resize(rgb, resized, cell, 0, 0, cv::INTER_AREA);
  return resized;
}

void label(cv::Mat& sheet, const std::string& text, cv::Point origin) {
  cv::putText(sheet, text, origin + cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
}

// Draws `path` into the cell, or a dark cell saying why it could not (the sheet goes on).
void draw(cv::Mat& sheet, const cv::Rect& target, const fs::path& path,
          std::vector<std::string>& problems) {
  try {
    fit(data::read_image(path), target.size()).copyTo(sheet(target));
  } catch (const std::exception& error) {
    sheet(target).setTo(cv::Scalar(60, 20, 20));
    label(sheet, "unreadable", {target.x, target.y});
    problems.push_back(error.what());
  }
}

}  // namespace

cv::Mat make_contact_sheet(catalog::Catalog& catalog, int samples, int cell_width,
                           std::vector<std::string>* problems) {
  std::vector<std::string> ignored;
  std::vector<std::string>& unreadable = problems ? *problems : ignored;
  // One column per output folder: a weather at one severity, or one network's weather.
  std::map<std::int64_t, std::map<std::string, catalog::RenditionRecord>> by_sample;
  std::set<std::string> weathers;
  for (catalog::RenditionRecord& r : catalog::RenditionStore(catalog).all()) {
    const std::string column = r.folder.empty() ? r.weather : r.folder;
    weathers.insert(column);
    by_sample[r.sample_id][column] = std::move(r);
  }
  std::vector<catalog::CatalogSample> rows;
  for (auto& row : catalog.samples())
    if (by_sample.count(row.sample.id) && static_cast<int>(rows.size()) < samples)
      rows.push_back(std::move(row));
  if (rows.empty()) return {};

  const double aspect = static_cast<double>(rows[0].sample.height) / rows[0].sample.width;
  const cv::Size cell(cell_width, std::max(1, static_cast<int>(cell_width * aspect)));
  const int columns = 1 + static_cast<int>(weathers.size());
  cv::Mat sheet(kLabelHeight + static_cast<int>(rows.size()) * (cell.height + kLabelHeight),
                columns * cell.width, CV_8UC3, cv::Scalar(30, 30, 30));
  int column = 0;
  label(sheet, "clear", {0, 0});
  for (const std::string& weather : weathers) label(sheet, weather, {++column * cell.width, 0});

  for (std::size_t i = 0; i < rows.size(); ++i) {
    const catalog::CatalogSample& row = rows[i];
    const int top = kLabelHeight + static_cast<int>(i) * (cell.height + kLabelHeight);
    label(sheet, row.sample.dataset + " " + row.sample.split + " " + row.sample.frame, {0, top});
    draw(sheet, cv::Rect(0, top + kLabelHeight, cell.width, cell.height),
         row.root / row.sample.files.left, unreadable);
    column = 0;
    for (const std::string& weather : weathers) {
      const cv::Rect target(++column * cell.width, top + kLabelHeight, cell.width, cell.height);
      const auto& renditions = by_sample[row.sample.id];
      const auto found = renditions.find(weather);
      if (found == renditions.end() || found->second.status == catalog::RenditionStatus::kFailed) {
        sheet(target).setTo(cv::Scalar(80, 80, 80));
        continue;
      }
      const catalog::RenditionRecord& r = found->second;
      draw(sheet, target, fs::path(r.output_root) / r.left_path, unreadable);
      if (r.consistency) {
        char score[32];
        std::snprintf(score, sizeof score, "consistency %.2f", *r.consistency);
        label(sheet, score, {target.x, top});
      }
    }
  }
  return sheet;
}

const core::OptionTable<PreviewRequest>& preview_request_options() {
  using Request = PreviewRequest;
  static const core::OptionTable<Request> table(
      "rose-synth preview",
      {
          core::catalog_file_option(&Request::db),
          core::text_option("out", &Request::out, "Output image, e.g. sheet.png").required_option(),
          core::number_option("samples", &Request::samples, 1, 1000, "Rows"),
          core::number_option("cell_width", &Request::cell_width, 32, 4096,
                              "Width of one cell in pixels"),
          core::switch_option("force", &Request::force,
                              "Replace an earlier picture at --out (never a dataset's file or a "
                              "catalog)"),
      });
  return table;
}

}  // namespace rose::translate
