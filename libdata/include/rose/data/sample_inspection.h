#pragma once

// Checks of a scanned sample before it enters the catalog.

#include <cstdint>
#include <filesystem>

#include "rose/data/stereo_sample.h"

namespace rose::data {

// A fingerprint of the sample's files (paths, sizes, modification times): equal fingerprints mean
// no file changed since the last index. Throws FileError naming a missing file and its role, e.g.
// "missing right image (file does not exist)".
std::uint64_t sample_files_fingerprint(const std::filesystem::path& root, const SampleFiles& files);

// What makes a frame the same frame in every catalog and on every machine: a hash of what its
// left image shows (decoded to 8-bit RGB, as the networks read it, with its size), so copies of a
// dataset agree, a lossless re-encode (another PNG compression, PNG to PPM) is the same frame, and
// another frame at the same relative path (another rendering of the built-in sample) differs. The
// indexer records it in the catalog; a training run records the frames it drew from by it
// (training_exposure.h). Decodes the image: read it from the catalog where it is recorded
// (catalog/indexed_sample.h). Throws FileError naming the left image when it cannot be decoded.
std::uint64_t frame_identity(const std::filesystem::path& root, const StereoSample& sample);

// The identity training records held before frames were known by their pixels: a hash of the
// dataset's name, the left image's size in bytes and its first 16 KiB. Read only to match the
// exposures of older checkpoints.
std::uint64_t file_head_identity(const std::filesystem::path& root, const StereoSample& sample);

// Reads the header of every image and ground-truth file and sets the sample's width and height.
// Throws FileError when a header is unreadable or truncated, or when a file's size differs from
// the left image's.
void inspect_sample(const std::filesystem::path& root, StereoSample& sample);

}  // namespace rose::data
