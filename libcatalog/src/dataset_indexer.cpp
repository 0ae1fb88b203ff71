#include "rose/catalog/dataset_indexer.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <iostream>
#include <unordered_set>

#include "rose/core/error.h"
#include "rose/core/progress.h"
#include "rose/data/sample_inspection.h"

namespace rose::catalog {
namespace fs = std::filesystem;

namespace {

// kIdentified: unchanged, but indexed before the catalog kept frame identities (schema 14).
enum class Outcome { kUnchanged, kIdentified, kNew, kChanged, kSkipped, kKept };

struct SampleResult {
  Outcome outcome = Outcome::kSkipped;
  std::uint64_t fingerprint = 0;
  std::uint64_t frame_identity = 0;
  std::int64_t sample_id = 0;  // of the catalog's row, for kIdentified
  data::ScanProblem problem;
};

SampleResult examine(const data::DatasetAdapter& adapter, const fs::path& root,
                     data::StereoSample& sample,
                     const std::unordered_map<std::string, StoredFingerprint>& stored) {
  SampleResult result;
  try {
    result.fingerprint = data::sample_files_fingerprint(root, sample.files);
    const auto known = stored.find(sample.files.left);
    if (known != stored.end() && known->second.fingerprint == result.fingerprint) {
      result.outcome = Outcome::kUnchanged;
      if (known->second.frame_identity == 0) {
        result.frame_identity = data::frame_identity(root, sample);
        result.sample_id = known->second.sample_id;
        result.outcome = Outcome::kIdentified;
      }
      return result;
    }
    data::inspect_sample(root, sample);
    sample.calibration = adapter.read_calibration(root, sample);
    result.frame_identity = data::frame_identity(root, sample);
    result.outcome = known == stored.end() ? Outcome::kNew : Outcome::kChanged;
  } catch (const core::FileError& error) {
    // A sample the catalog holds stays as it is: its renditions and scores must not vanish
    // because a file could not be read today. Jobs that load it will fail it by name until it is
    // readable again (its fingerprint no longer matches).
    result.outcome = stored.count(sample.files.left) ? Outcome::kKept : Outcome::kSkipped;
    result.problem = {error.path().string(), error.problem()};
  }
  return result;
}

}  // namespace

IndexReport index_dataset(Catalog& catalog, const data::DatasetAdapter& adapter,
                          const fs::path& root_argument, const IndexOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(root_argument, ec))
    throw core::FileError(root_argument, "dataset root does not exist or is not a folder");
  const fs::path root = fs::absolute(root_argument).lexically_normal();

  data::ScanResult scan;
  try {
    scan = adapter.scan(root);
  } catch (const core::UnreadableError& error) {
    // Part of the tree could not be listed: taking it for empty would drop or downgrade samples.
    IndexReport report;
    report.incomplete = true;
    report.skipped.push_back(
        {error.path().string(), error.problem() + "; the catalog was left unchanged"});
    if (options.run_id)
      catalog.record_problem(options.run_id, error.path().string(), error.problem());
    return report;
  }
  if (options.split) {
    auto& samples = scan.samples;
    samples.erase(
        std::remove_if(samples.begin(), samples.end(),
                       [&](const data::StereoSample& s) { return s.split != *options.split; }),
        samples.end());
  }
  if (scan.samples.empty())
    throw core::FileError(root, "no " + adapter.name() + " samples found" +
                                    (options.split ? " in split '" + *options.split + "'" : ""));

  IndexReport report;
  report.scanned = scan.samples.size();
  report.skipped = scan.problems;
  report.dataset_id = catalog.ensure_dataset(adapter.name(), root);
  const auto stored = catalog.sample_fingerprints(report.dataset_id);

  tbb::task_arena arena(options.jobs > 0 ? options.jobs : tbb::task_arena::automatic);
  core::Progress progress("index " + adapter.name(), scan.samples.size(),
                          options.progress ? *options.progress : std::cerr,
                          options.progress == nullptr);
  std::unordered_set<std::string> seen;
  const std::size_t batch = std::max<std::size_t>(1, options.batch_size);
  for (std::size_t begin = 0; begin < scan.samples.size(); begin += batch) {
    const std::size_t end = std::min(scan.samples.size(), begin + batch);
    std::vector<SampleResult> results(end - begin);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i)
          results[i - begin] = examine(adapter, root, scan.samples[i], stored);
        progress.advance(range.size());
      });
    });
    // The single writer: this thread, one transaction per batch, so a killed index keeps every
    // finished batch and the next run skips those samples as unchanged.
    catalog.write_transaction([&] {
      for (std::size_t i = begin; i < end; ++i) {
        const data::StereoSample& sample = scan.samples[i];
        const SampleResult& result = results[i - begin];
        seen.insert(sample.files.left);
        switch (result.outcome) {
          case Outcome::kUnchanged:
            ++report.unchanged;
            break;
          case Outcome::kIdentified:
            catalog.set_frame_identity(result.sample_id, result.frame_identity);
            ++report.unchanged;
            break;
          case Outcome::kNew:
          case Outcome::kChanged:
            catalog.upsert_sample(report.dataset_id, sample, result.fingerprint,
                                  result.frame_identity);
            ++(result.outcome == Outcome::kNew ? report.added : report.updated);
            break;
          case Outcome::kSkipped:
          case Outcome::kKept:
            if (result.outcome == Outcome::kKept) ++report.kept;
            report.skipped.push_back(result.problem);
            if (options.run_id)
              catalog.record_problem(options.run_id, result.problem.path, result.problem.problem);
            break;
        }
      }
    });
  }
  progress.finish();

  catalog.write_transaction([&] {
    for (const auto& [left, entry] : stored) {
      if (seen.count(left) || (options.split && entry.split != *options.split)) continue;
      catalog.delete_sample(entry.sample_id);
      ++report.removed;
    }
    if (options.run_id)
      for (const data::ScanProblem& problem : scan.problems)
        catalog.record_problem(options.run_id, problem.path, problem.problem);
  });
  return report;
}

}  // namespace rose::catalog
