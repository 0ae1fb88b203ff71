#include "rose/data/calibration_io.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>

#include "rose/core/error.h"
#include "rose/core/regular_file.h"
#include "rose/data/pickled_arrays.h"

namespace rose::data {
namespace fs = std::filesystem;

namespace {

std::ifstream open_text(const fs::path& path) {
  core::regular_file_size(path, "a calibration file");
  std::ifstream in(path);
  if (!in) {
    std::error_code ec;
    throw core::FileError(path, fs::exists(path, ec) ? "cannot open" : "file does not exist");
  }
  return in;
}

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

// Parses all numbers of `text`; returns false if any token is not a number.
bool parse_numbers(const std::string& text, std::vector<double>& numbers) {
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0') return false;
    numbers.push_back(value);
  }
  return true;
}

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Every number a reader uses must be finite ("nan", "inf" and "1e999" parse as numbers).
void require_finite(const fs::path& path, const std::string& key,
                    const std::vector<double>& numbers) {
  for (std::size_t i = 0; i < numbers.size(); ++i)
    if (!std::isfinite(numbers[i]))
      throw core::FileError(path, "malformed calibration: '" + key + "' has a non-finite value (" +
                                      format_number(numbers[i]) + " at position " +
                                      std::to_string(i + 1) + ")");
}

const std::vector<double>& require(const fs::path& path, const KeyValueCalibration& values,
                                   const std::string& key, std::size_t count) {
  const auto it = values.find(key);
  if (it == values.end())
    throw core::FileError(path, "malformed calibration: no '" + key + "' entry");
  if (it->second.size() != count)
    throw core::FileError(path, "malformed calibration: '" + key + "' has " +
                                    std::to_string(it->second.size()) + " numbers, expected " +
                                    std::to_string(count));
  require_finite(path, key, it->second);
  return it->second;
}

// `quantity` ("focal length fx", "baseline") must be finite and positive; `source` names the
// entries it came from.
void require_positive(const fs::path& path, const std::string& quantity, double value,
                      const std::string& source) {
  if (!(std::isfinite(value) && value > 0.0))
    throw core::FileError(path, "malformed calibration: " + quantity + " from " + source +
                                    " must be finite and positive (got " + format_number(value) +
                                    ")");
}

// The checks every reader ends with: focal lengths and the baseline finite and positive, the
// principal point and doffs finite.
void require_valid(const fs::path& path, const Calibration& c, const std::string& intrinsics,
                   const std::string& baseline) {
  require_positive(path, "focal length fx", c.fx, intrinsics);
  require_positive(path, "focal length fy", c.fy, intrinsics);
  require_positive(path, "baseline", c.baseline_m, baseline);
  for (const auto& [quantity, value] : {std::pair<const char*, double>{"principal point cx", c.cx},
                                        {"principal point cy", c.cy},
                                        {"doffs (cx_right - cx_left)", c.doffs}})
    if (!std::isfinite(value))
      throw core::FileError(path,
                            std::string("malformed calibration: ") + quantity + " is not finite");
}

std::string both(const std::string& left_key, const std::string& right_key) {
  return "'" + left_key + "' and '" + right_key + "'";
}

// The rows of camera 0 and camera 1 at `frame` in a Virtual KITTI 2 camera table (intrinsic.txt,
// extrinsic.txt): a header of `columns` names beginning "frame cameraID", then rows of `columns`
// numbers in frame order. Every sample of a scene reads the tables for its own frame, so the rows
// of other frames are passed over after their first number (the rest is not parsed) and reading
// stops at the frame's second row. Each row comes back without its frame and camera numbers.
std::array<std::vector<double>, 2> read_vkitti2_rows(const fs::path& path, std::size_t columns,
                                                     int frame) {
  std::ifstream in = open_text(path);
  std::string line;
  std::getline(in, line);
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte-order mark
  std::istringstream header_words(line);
  const std::vector<std::string> header{std::istream_iterator<std::string>(header_words), {}};
  if (header.size() != columns || header[0] != "frame" || header[1] != "cameraID")
    throw core::FileError(path, "malformed calibration: the first line is not the header of " +
                                    std::to_string(columns) +
                                    " columns beginning 'frame cameraID'");
  std::array<std::vector<double>, 2> rows;
  int line_number = 1;
  while ((rows[0].empty() || rows[1].empty()) && std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    char* end = nullptr;
    const long row_frame = std::strtol(line.c_str(), &end, 10);
    if (end != line.c_str() && row_frame != frame && std::isspace(static_cast<unsigned char>(*end)))
      continue;
    const std::string where = "line " + std::to_string(line_number);
    std::vector<double> numbers;
    if (!parse_numbers(line, numbers))
      throw core::FileError(path, "malformed calibration: " + where + " is not all numbers");
    if (numbers.size() != columns)
      throw core::FileError(
          path, "malformed calibration: " + where + " has " + std::to_string(numbers.size()) +
                    " numbers where the header names " + std::to_string(columns) + " columns");
    if (numbers[0] != frame || (numbers[1] != 0 && numbers[1] != 1)) continue;
    require_finite(path, where, numbers);
    rows[numbers[1] == 1 ? 1 : 0].assign(numbers.begin() + 2, numbers.end());
  }
  for (int camera : {0, 1})
    if (rows[camera].empty())
      throw core::FileError(path, "malformed calibration: no row for frame " +
                                      std::to_string(frame) + ", camera " + std::to_string(camera));
  return rows;
}

}  // namespace

KeyValueCalibration read_key_value_calibration(const fs::path& path) {
  std::ifstream in = open_text(path);
  KeyValueCalibration values;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos)
      throw core::FileError(
          path, "malformed calibration: line " + std::to_string(line_number) + " has no 'key:'");
    std::vector<double> numbers;
    if (!parse_numbers(line.substr(colon + 1), numbers)) numbers.clear();  // dates, names
    values[trim(line.substr(0, colon))] = std::move(numbers);
  }
  if (values.empty()) throw core::FileError(path, "malformed calibration: the file is empty");
  return values;
}

Calibration calibration_from_projections(const fs::path& path, const KeyValueCalibration& values,
                                         const std::string& left_key,
                                         const std::string& right_key) {
  const auto& left = require(path, values, left_key, 12);
  const auto& right = require(path, values, right_key, 12);
  Calibration calibration;
  calibration.fx = left[0];
  calibration.cx = left[2];
  calibration.fy = left[5];
  calibration.cy = left[6];
  calibration.doffs = right[2] - left[2];
  if (calibration.fx > 0.0) calibration.baseline_m = (left[3] - right[3]) / calibration.fx;
  return calibration;
}

Calibration read_kitti2012_calibration(const fs::path& path) {
  const KeyValueCalibration values = read_key_value_calibration(path);
  const bool colour = values.count("P2") && values.count("P3");
  const std::string left = colour ? "P2" : "P0";
  const std::string right = colour ? "P3" : "P1";
  Calibration calibration = calibration_from_projections(path, values, left, right);
  require_valid(path, calibration, "'" + left + "'", both(left, right));
  return calibration;
}

Calibration read_kitti2015_calibration(const fs::path& path) {
  Calibration calibration = calibration_from_projections(path, read_key_value_calibration(path),
                                                         "P_rect_02", "P_rect_03");
  require_valid(path, calibration, "'P_rect_02'", both("P_rect_02", "P_rect_03"));
  return calibration;
}

Calibration read_drivingstereo_calibration(const fs::path& path) {
  const KeyValueCalibration values = read_key_value_calibration(path);
  Calibration calibration = calibration_from_projections(path, values, "P_rect_101", "P_rect_103");
  std::string baseline_source = both("P_rect_101", "P_rect_103");
  if (calibration.baseline_m <= 0.0) {
    const auto it = values.find("T_103");
    if (it != values.end() && it->second.size() == 3) {
      require_finite(path, "T_103", it->second);
      calibration.baseline_m = std::hypot(it->second[0], it->second[1], it->second[2]);
      baseline_source = "'T_103'";
    }
  }
  require_valid(path, calibration, "'P_rect_101'", baseline_source);
  return calibration;
}

Calibration read_middlebury_calibration(const fs::path& path) {
  std::ifstream in = open_text(path);
  std::map<std::string, std::string> entries;
  std::string line;
  while (std::getline(in, line)) {
    const auto equals = line.find('=');
    if (equals != std::string::npos)
      entries[trim(line.substr(0, equals))] = trim(line.substr(equals + 1));
  }
  auto matrix = [&](const std::string& key) {
    const auto it = entries.find(key);
    if (it == entries.end())
      throw core::FileError(path, "malformed calibration: no '" + key + "' entry");
    std::string text = it->second;
    for (char& c : text)
      if (c == '[' || c == ']' || c == ';') c = ' ';
    std::vector<double> numbers;
    if (!parse_numbers(text, numbers) || numbers.size() != 9)
      throw core::FileError(path, "malformed calibration: '" + key + "' is not a 3x3 matrix");
    require_finite(path, key, numbers);
    return numbers;
  };
  auto number = [&](const std::string& key) {
    const auto it = entries.find(key);
    std::vector<double> numbers;
    if (it == entries.end() || !parse_numbers(it->second, numbers) || numbers.size() != 1)
      throw core::FileError(path,
                            "malformed calibration: '" + key + "' is missing or not a number");
    require_finite(path, key, numbers);
    return numbers[0];
  };
  const auto cam0 = matrix("cam0");
  const auto cam1 = matrix("cam1");
  Calibration calibration;
  calibration.fx = cam0[0];
  calibration.cx = cam0[2];
  calibration.fy = cam0[4];
  calibration.cy = cam0[5];
  calibration.doffs = entries.count("doffs") ? number("doffs") : cam1[2] - cam0[2];
  calibration.baseline_m = number("baseline") / 1000.0;
  require_valid(path, calibration, "'cam0'", "'baseline'");
  return calibration;
}

Calibration read_ms2_calibration(const fs::path& path) {
  const NumericArrayDict arrays = read_pickled_array_dict(path);
  const auto intrinsics = arrays.find("K_rgbL");
  const auto translation = arrays.find("T_rgbR");
  if (intrinsics == arrays.end() || intrinsics->second.values.size() != 9)
    throw core::FileError(path, "malformed calibration: no 3x3 'K_rgbL' entry");
  if (translation == arrays.end() || translation->second.values.size() < 3)
    throw core::FileError(path, "malformed calibration: no 'T_rgbR' translation");
  const auto& k = intrinsics->second.values;
  require_finite(path, "K_rgbL", k);
  require_finite(path, "T_rgbR", translation->second.values);
  Calibration calibration;
  calibration.fx = k[0];
  calibration.cx = k[2];
  calibration.fy = k[4];
  calibration.cy = k[5];
  const double tx = std::abs(translation->second.values[0]);
  // MS2 stores the translation in millimetres (~299); a value under 10 can only be metres.
  calibration.baseline_m = tx >= 10.0 ? tx / 1000.0 : tx;
  require_valid(path, calibration, "'K_rgbL'", "'T_rgbR'");
  return calibration;
}

Calibration read_vkitti2_calibration(const fs::path& intrinsics, const fs::path& extrinsics,
                                     int frame) {
  const auto k = read_vkitti2_rows(intrinsics, 6, frame);      // K[0,0] K[1,1] K[0,2] K[1,2]
  const auto pose = read_vkitti2_rows(extrinsics, 18, frame);  // world to camera, 4x4 row-major
  // The camera centre of a world-to-camera [R | t] is -R^T t.
  const auto centre = [](const std::vector<double>& m) {
    std::array<double, 3> c{};
    for (int j = 0; j < 3; ++j) c[j] = -(m[j] * m[3] + m[4 + j] * m[7] + m[8 + j] * m[11]);
    return c;
  };
  const auto left = centre(pose[0]);
  const auto right = centre(pose[1]);
  Calibration calibration;
  calibration.fx = k[0][0];
  calibration.fy = k[0][1];
  calibration.cx = k[0][2];
  calibration.cy = k[0][3];
  calibration.doffs = k[1][2] - k[0][2];
  calibration.baseline_m = std::hypot(right[0] - left[0], right[1] - left[1], right[2] - left[2]);
  const std::string at = " at frame " + std::to_string(frame);
  require_positive(extrinsics, "baseline", calibration.baseline_m,
                   "the camera 0 and camera 1 poses" + at);
  require_valid(intrinsics, calibration, "camera 0's row" + at, "extrinsic.txt");
  return calibration;
}

std::string format_kitti2015_calibration(const Calibration& c) {
  auto projection = [&](double tx) {
    std::ostringstream out;
    out.precision(16);  // round-trips every double
    out << std::scientific << c.fx << ' ' << 0.0 << ' ' << c.cx << ' ' << tx << ' ' << 0.0 << ' '
        << c.fy << ' ' << c.cy << ' ' << 0.0 << ' ' << 0.0 << ' ' << 0.0 << ' ' << 1.0 << ' '
        << 0.0;
    return out.str();
  };
  std::ostringstream out;
  out << "calib_time: procedural\n"
      << "P_rect_02: " << projection(0.0) << '\n'
      << "P_rect_03: " << projection(-c.fx * c.baseline_m) << '\n';
  return out.str();
}

}  // namespace rose::data
