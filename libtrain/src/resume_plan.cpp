#include "rose/train/resume_plan.h"

#include <algorithm>
#include <cstdio>

#include "rose/core/atomic_file.h"
#include "rose/core/error.h"

namespace rose::train {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The step a step checkpoint's name says it holds (step_checkpoint's names), none for another name.
std::optional<std::int64_t> step_in_name(const fs::path& file) {
  const std::string stem = file.stem().string();  // "step-000009"
  if (stem.rfind("step-", 0) != 0 || stem.size() == 5 || stem.size() > 5 + 18 ||
      stem.find_first_not_of("0123456789", 5) != std::string::npos)
    return std::nullopt;
  return std::stoll(stem.substr(5));
}

// last.ckpt first, then the step checkpoints in name order (a listing's order is the file
// system's); temporaries of killed writes are no checkpoints.
std::vector<fs::path> checkpoint_files(const fs::path& out_dir, const fs::path& last) {
  std::vector<fs::path> steps;
  std::error_code ec;
  for (auto it = fs::directory_iterator(out_dir / "checkpoints", ec);
       !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind("step-", 0) == 0 && it->path().extension() == ".ckpt" &&
        name.find(core::kTemporaryMarker) == std::string::npos)
      steps.push_back(it->path());
  }
  std::sort(steps.begin(), steps.end());
  std::vector<fs::path> files;
  if (fs::exists(last, ec)) files.push_back(last);
  files.insert(files.end(), steps.begin(), steps.end());
  return files;
}

}  // namespace

ResumePlan find_resume_checkpoint(const fs::path& out_dir) {
  ResumePlan plan;
  const fs::path last = out_dir / "last.ckpt";
  const std::vector<fs::path> files = checkpoint_files(out_dir, last);
  struct Candidate {
    fs::path file;
    std::int64_t step = 0;
  };
  std::vector<Candidate> candidates;
  std::string problems;
  const auto add_problem = [&](const core::FileError& error) {
    problems += std::string(problems.empty() ? "" : "; ") + error.what();
  };
  for (const fs::path& file : files) {
    try {
      const std::int64_t step = model::checkpoint_step(file);
      const std::optional<std::int64_t> named = step_in_name(file);
      if (named && *named != step)
        plan.notes.push_back("warning: " + file.string() + " holds step " + std::to_string(step) +
                             ", not the step " + std::to_string(*named) +
                             " its name says; checkpoints are taken by the step they hold");
      candidates.push_back({file, step});
    } catch (const core::NewerFormatError&) {
      throw;  // a newer toolkit's run: never passed over for an older file and overwritten
    } catch (const core::FileError& error) {
      add_problem(error);
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.step > b.step; });
  const auto newest_link = std::find_if(candidates.begin(), candidates.end(),
                                        [&](const Candidate& c) { return c.file == last; });
  for (const Candidate& candidate : candidates) {
    try {
      plan.checkpoint = model::load_checkpoint(candidate.file);
    } catch (const core::NewerFormatError&) {
      throw;
    } catch (const core::FileError& error) {
      add_problem(error);
      continue;
    }
    // A checkpoint that loads but whose record of the run does not read is refused, not passed
    // over: an older file would start the run again from an earlier step.
    plan.state = training_state_of(*plan.checkpoint, candidate.file);
    if (candidate.file != last) {
      std::string why = problems;
      if (why.empty())
        why = newest_link == candidates.end()
                  ? last.filename().string() + " is missing"
                  : "it holds step " + std::to_string(candidate.step) + ", later than " +
                        last.filename().string() + "'s " + std::to_string(newest_link->step);
      plan.notes.push_back("resuming from " + candidate.file.string() + ": " + why);
    }
    plan.from = candidate.file;
    return plan;
  }
  if (!files.empty())
    throw core::FileError(out_dir, "holds checkpoints and none of them reads (" + problems +
                                       "); give another --out, or remove the folder to start "
                                       "over");
  return plan;
}

std::int64_t ResumePlan::step() const { return state ? state->record.step : 0; }

std::string differing_key(const json& a, const json& b) {
  for (const auto& [key, value] : a.items())
    if (!b.contains(key) || b[key] != value) return key;
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) return key;
  return "";
}

fs::path step_checkpoint(const fs::path& out_dir, int step) {
  char name[32];
  std::snprintf(name, sizeof name, "step-%06d.ckpt", step);
  return out_dir / "checkpoints" / name;
}

void require_same_run(const ResumePlan& plan, const TrainingRecipe& recipe,
                      const fs::path& out_dir) {
  if (!plan.checkpoint) return;
  if (plan.checkpoint->network != "rose")
    throw core::MismatchError(*plan.from, "the last checkpoint holds a " +
                                              plan.checkpoint->network + " network, not rose");
  const json before = training_identity(plan.state->recipe);
  const json now = training_identity(recipe.to_json());
  if (before != now)
    throw core::UsageError(out_dir.string() + " holds a run of another recipe (" +
                           differing_key(before, now) +
                           " differs); give another --out or remove the folder");
}

void require_resumed_network(const ResumePlan& plan, const model::RoseConfig& network) {
  if (!plan.checkpoint) return;
  // load_checkpoint made sure the recorded configuration reads.
  const json recorded = model::to_json(model::rose_config_from_json(plan.checkpoint->config));
  const json wanted = model::to_json(network);
  if (recorded != wanted)
    throw core::MismatchError(*plan.from, "its network differs from the recipe's (" +
                                              differing_key(recorded, wanted) +
                                              "); give another --out or remove the folder");
}

}  // namespace rose::train
