#include "rose/data/earlier_outputs.h"

#include <exception>

#include "rose/data/dataset_layout.h"
#include "rose/data/disparity_io.h"
#include "rose/data/image_io.h"

namespace rose::data {

namespace fs = std::filesystem;

namespace {

// Empty when `path` reads with `read` and lies in no dataset's layout, else what it is.
template <typename Read>
std::string output_difference(const fs::path& path, const std::string& kind, Read read) {
  if (const std::string dataset = dataset_layout_of(path); !dataset.empty())
    return "a file where a dataset keeps its own (the " + dataset + " layout)";
  try {
    if (!read(path)) return "no " + kind;
  } catch (const std::exception&) {
    return "no " + kind + " this toolkit reads";
  }
  return "";
}

}  // namespace

core::OutputKind earlier_disparity_map() {
  return {"an earlier disparity map", [](const fs::path& path) {
            return output_difference(path, "disparity map", [](const fs::path& file) {
              return !read_disparity(file).empty();
            });
          }};
}

core::OutputKind earlier_picture() {
  return {"an earlier picture", [](const fs::path& path) {
            return output_difference(path, "8-bit colour picture", [](const fs::path& file) {
              return read_image(file).type() == CV_8UC3;
            });
          }};
}

}  // namespace rose::data
