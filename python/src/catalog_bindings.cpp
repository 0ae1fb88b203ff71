#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "frames.h"
#include "json_objects.h"
#include "option_keywords.h"
#include "rose/catalog/catalog.h"
#include "rose/catalog/catalog_selection.h"
#include "rose/catalog/indexed_sample.h"
#include "rose/catalog/sample_json.h"
#include "rose/core/error.h"
#include "rose/core/json_text.h"

namespace rose::python {

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

using catalog::CatalogSample;
using catalog::ListedRendition;

// The filters of `rose-synth list`, read by its table (a severity is a whole number 0 to 5, a
// sequence list may name a manifest's list).
catalog::CatalogSelection selection_of(const py::kwargs& filters) {
  return read_keywords(catalog::catalog_selection_options(), json_of(filters, "filters"));
}

// The sample's files by role ("left", "disparity", ...), absolute.
py::dict files_of(const CatalogSample& row) {
  py::dict files;
  for (const data::SampleFileRef& file : data::list_files(row.sample.files))
    files[py::str(file.role)] = row.root / file.path;
  return files;
}

}  // namespace

void bind_catalog(py::module_& module) {
  py::class_<catalog::DatasetRecord>(module, "Dataset", "A dataset the catalog indexes")
      .def_readonly("id", &catalog::DatasetRecord::id)
      .def_readonly("name", &catalog::DatasetRecord::adapter, "Its adapter: kitti2015, ...")
      .def_readonly("root", &catalog::DatasetRecord::root)
      .def("__repr__", [](const catalog::DatasetRecord& dataset) {
        return "<Dataset " + dataset.adapter + " at " + dataset.root.string() + ">";
      });

  py::class_<CatalogSample>(module, "Sample", "A clear stereo pair as the catalog indexed it")
      .def_property_readonly("id", [](const CatalogSample& row) { return row.sample.id; })
      .def_property_readonly("dataset", [](const CatalogSample& row) { return row.sample.dataset; })
      .def_property_readonly("split", [](const CatalogSample& row) { return row.sample.split; })
      .def_property_readonly("sequence",
                             [](const CatalogSample& row) { return row.sample.sequence; })
      .def_property_readonly("frame", [](const CatalogSample& row) { return row.sample.frame; })
      .def_property_readonly("weather", [](const CatalogSample& row) { return row.sample.weather; })
      .def_property_readonly("width", [](const CatalogSample& row) { return row.sample.width; })
      .def_property_readonly("height", [](const CatalogSample& row) { return row.sample.height; })
      .def_readonly("root", &CatalogSample::root)
      .def_property_readonly("files", &files_of, "Its files by role, absolute paths")
      .def_property_readonly(
          "has_ground_truth",
          [](const CatalogSample& row) { return data::has_ground_truth(row.sample.files); })
      .def_property_readonly(
          "calibration",
          [](const CatalogSample& row) { return calibration_dict(row.sample.calibration); })
      .def_property_readonly(
          "identity",
          [](const CatalogSample& row) {
            return data::identity_hex(data::sample_identity(row.sample));
          },
          "What identifies it in every catalog (its dataset and left image), as 16 hex digits")
      .def_property_readonly(
          "frame_identity",
          [](const CatalogSample& row) { return data::identity_hex(catalog::frame_identity(row)); },
          "What its left image shows, as 16 hex digits: what a training run records of it")
      .def(
          "as_dict", [](const CatalogSample& row) { return python_of(catalog::to_json(row)); },
          "As rose-synth list --json prints it")
      .def(
          "load",
          [](const CatalogSample& row, bool images, const std::string& maps) {
            return load_frame(row, std::nullopt, images, maps);
          },
          images_argument(), maps_argument(),
          (std::string("Its pixels and ground truth as a Frame; images=False reads the ground "
                       "truth only; ") +
           kMapsHelp)
              .c_str())
      .def("__repr__", [](const CatalogSample& row) {
        return "<Sample " + std::to_string(row.sample.id) + " " + row.sample.dataset + " " +
               row.sample.split + " " + row.sample.files.left + ">";
      });

  py::class_<ListedRendition>(module, "Rendition",
                              "An adverse version of a sample, as rose-synth run recorded it")
      .def_property_readonly("id",
                             [](const ListedRendition& listed) { return listed.rendition.id; })
      .def_readonly("sample", &ListedRendition::sample)
      .def_property_readonly("weather",
                             [](const ListedRendition& listed) { return listed.rendition.weather; })
      .def_property_readonly(
          "severity", [](const ListedRendition& listed) { return listed.rendition.severity; })
      .def_property_readonly("status",
                             [](const ListedRendition& listed) {
                               return catalog::rendition_status_name(listed.rendition.status);
                             })
      .def_property_readonly(
          "translator", [](const ListedRendition& listed) { return listed.rendition.translator; })
      .def_property_readonly(
          "split_label", [](const ListedRendition& listed) { return listed.rendition.split_label; })
      .def_property_readonly(
          "depth_source",
          [](const ListedRendition& listed) { return listed.rendition.depth_source; },
          "gt (the sample's ground truth) or the predictor that estimated it; '' for a network")
      .def_property_readonly(
          "consistency", [](const ListedRendition& listed) { return listed.rendition.consistency; },
          "Stereo inconsistency of the scene-attached part (None: not scored)")
      .def_property_readonly(
          "pair_consistency",
          [](const ListedRendition& listed) { return listed.rendition.pair_consistency; })
      .def_property_readonly(
          "view_consistency",
          [](const ListedRendition& listed) { return listed.rendition.view_consistency; })
      .def_property_readonly("folder",
                             [](const ListedRendition& listed) { return listed.rendition.folder; })
      .def_property_readonly("left",
                             [](const ListedRendition& listed) -> std::optional<fs::path> {
                               if (listed.rendition.left_path.empty()) return std::nullopt;
                               return fs::path(listed.rendition.output_root) /
                                      listed.rendition.left_path;
                             })
      .def_property_readonly("right",
                             [](const ListedRendition& listed) -> std::optional<fs::path> {
                               if (listed.rendition.right_path.empty()) return std::nullopt;
                               return fs::path(listed.rendition.output_root) /
                                      listed.rendition.right_path;
                             })
      .def_property_readonly("parameters",
                             [](const ListedRendition& listed) {
                               return python_of(core::parse_json(
                                   listed.rendition.parameters_json,
                                   fs::path(listed.rendition.output_root) / listed.rendition.folder,
                                   "its recorded parameters"));
                             })
      .def(
          "as_dict",
          [](const ListedRendition& listed) { return python_of(catalog::to_json(listed)); },
          "As rose-synth list --renditions --json prints it")
      .def(
          "load",
          [](const ListedRendition& listed, bool images, const std::string& maps) {
            return load_frame(listed.sample, listed.rendition, images, maps);
          },
          images_argument(), maps_argument(),
          (std::string("Its adverse pixels with its sample's ground truth as a Frame; ") +
           kMapsHelp)
              .c_str())
      .def("__repr__", [](const ListedRendition& listed) {
        return "<Rendition " + std::to_string(listed.rendition.id) + " " +
               listed.rendition.split_label + " of sample " +
               std::to_string(listed.sample.sample.id) + ">";
      });

  py::class_<catalog::Catalog>(module, "Catalog",
                               "A catalog opened for reading: nothing is written to the file, "
                               "and a writer (rose-synth run) may work on it meanwhile")
      .def(py::init(&catalog::Catalog::open_to_read), py::arg("path"))
      .def_property_readonly("path", &catalog::Catalog::path)
      .def_property_readonly("schema_version", &catalog::Catalog::schema_version)
      .def("datasets", &catalog::Catalog::datasets)
      .def(
          "samples",
          [](const catalog::Catalog& catalog, const py::kwargs& filters) {
            const catalog::CatalogSelection selection = selection_of(filters);
            if (const std::optional<std::string> key = catalog::rendition_filter_in(selection))
              throw core::UsageError(*key + " selects renditions: use renditions()");
            return catalog::select_samples(catalog, selection);
          },
          "The samples the filters keep (dataset, split, sequences, weather), in id order")
      .def(
          "renditions",
          [](catalog::Catalog& catalog, const py::kwargs& filters) {
            return catalog::select_renditions(catalog, selection_of(filters));
          },
          "The renditions the filters keep (those of samples() and severity, split_label, "
          "status, translator, depth_source, max_inconsistency), in id order")
      .def("__repr__", [](const catalog::Catalog& catalog) {
        return "<Catalog " + catalog.path().string() + ">";
      });
}

}  // namespace rose::python
