#include "rose/train/trainer.h"

#include <fcntl.h>
#include <sys/file.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "rose/catalog/catalog.h"
#include "rose/core/atomic_file.h"
#include "rose/core/error.h"
#include "rose/core/output_file.h"
#include "rose/core/progress.h"
#include "rose/data/training_exposure.h"
#include "rose/model/checkpoint.h"
#include "rose/model/module_provenance.h"
#include "rose/model/rose_network.h"
#include "rose/model/weights_file.h"
#include "rose/torchscript/compute_device.h"
#include "rose/torchscript/torchscript_file.h"
#include "rose/train/epoch_sampler.h"
#include "rose/train/gradient_averager.h"
#include "rose/train/learning_rate.h"
#include "rose/train/loss_scale.h"
#include "rose/train/optimizer_state.h"
#include "rose/train/resume_plan.h"
#include "rose/train/starting_weights.h"
#include "rose/train/training_network.h"
#include "rose/train/training_objective.h"
#include "rose/train/training_set.h"
#include "rose/train/training_state.h"

namespace rose::train {

namespace fs = std::filesystem;

namespace {

// How often the end of a run waits for a busy catalog (each wait the catalog's busy timeout).
constexpr int kLastFlushAttempts = 6;

// The first parameter with a value that is not finite, "" when all are.
std::string non_finite_parameter(torch::nn::Module& network) {
  torch::NoGradGuard no_grad;
  for (const auto& parameter : network.named_parameters())
    if (!torch::isfinite(parameter.value()).all().item<bool>()) return parameter.key();
  return "";
}

std::string format_terms(const BatchLoss& loss) {
  char text[48];
  std::snprintf(text, sizeof text, "loss %.4f", loss.total.item<double>());
  return text;
}

// A self-supervised step learns without labels; renditions whose fog, rain and lights took the
// ground truth as depth would hand them to it through the inputs.
void refuse_labelled_inputs(const TrainingRecipe& recipe, const TrainingSet& set,
                            const fs::path& catalog) {
  const std::size_t labelled = set.ground_truth_depth_renditions();
  if (recipe.step == TrainingStep::kPretrain || labelled == 0 ||
      recipe.data.ground_truth_depth_renditions_allowed)
    return;
  throw core::FileError(
      catalog, std::to_string(labelled) + " of the " + std::to_string(set.renditions()) +
                   " renditions the " + training_step_name(recipe.step) +
                   " step would draw from were made with the ground truth as depth (rose-synth "
                   "run --depth gt), e.g. " +
                   set.ground_truth_depth_example().string() +
                   ": self-supervised inputs shaped by the labels. Make them from an estimate "
                   "(rose-synth run --db " +
                   catalog.string() +
                   " --out DIR --weather ... --depth sgbm, or raft-stereo:FILE / rose:FILE), or "
                   "set rendition_depth: any in the recipe to train on them on purpose");
}

}  // namespace

struct Trainer::State {
  TrainingRecipe recipe;
  fs::path out_dir;
  TrainerOptions options;
  model::RoseNetwork network{nullptr};
  torch::Device device = torch::kCPU;   // where the network trains (recipe device)
  std::optional<LossScale> loss_scale;  // fp16 only
  std::vector<std::unique_ptr<TrainingSet>> sets;
  std::vector<std::size_t> offsets;  // first global index of each set
  std::unique_ptr<EpochSampler> sampler;
  NamedParameters parameters;
  std::unique_ptr<torch::optim::AdamW> optimizer;
  std::unique_ptr<TrainingObjective> objective;
  std::unique_ptr<catalog::Catalog> catalog;  // rank 0: the training log's catalog
  std::unique_ptr<catalog::TrainingLog> log;
  std::int64_t training_run = 0;
  int step = 0;                        // updates done
  model::ModuleProvenance modules;     // where each module's weights came from
  std::set<std::uint64_t> drawn;       // the frames this run draws from (their identities)
  std::size_t drawn_samples = 0;       // the catalog samples that show them
  std::size_t ground_truth_depth = 0;  // of its renditions, those made with the labels as depth
  cv::Size smallest{INT32_MAX, INT32_MAX};       // the narrowest and the lowest training images
  data::TrainingExposure exposure;               // those, with what its init and teacher had seen
  std::map<std::string, std::string> module_of;  // parameter name -> top-level module
  std::optional<ValidationRecord> validation;    // the last one
  double last_loss = 0, samples_per_s = 0;
  mutable std::mutex problems_mutex;
  mutable std::vector<catalog::RunProblem> failed_examples;  // guarded by problems_mutex
  std::size_t reported_problems = 0;

  bool writes() const { return options.averager->rank() == 0; }

  int lock_fd = -1;  // OUT/.lock, held (flock) while this process trains into OUT
  ~State() {
    if (lock_fd >= 0) ::close(lock_fd);
  }
  void hold_folder_lock() {
    fs::create_directories(out_dir);
    const fs::path path = run_lock_path(out_dir);  // what `rose-train status` looks at
    lock_fd = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (lock_fd < 0) throw core::FileError(path, "cannot create the run's lock file");
    if (::flock(lock_fd, LOCK_EX | LOCK_NB) != 0)
      throw core::UsageError("another rose-train run is training into " + out_dir.string() +
                             "; wait for it or give another --out");
  }
  std::size_t skipped_examples() const {
    std::lock_guard lock(problems_mutex);
    return failed_examples.size();
  }
  std::size_t size() const { return offsets.empty() ? 0 : offsets.back() + sets.back()->size(); }

  TrainingExample load_example(std::size_t index, std::size_t epoch) const {
    std::size_t set = offsets.size() - 1;
    while (offsets[set] > index) --set;
    return sets[set]->load(index - offsets[set], epoch, recipe.seed, example_options(recipe));
  }

  TrainingBatch load_batch(int batch_step) const {
    const std::vector<std::size_t> indices = sampler->batch(
        static_cast<std::size_t>(batch_step), static_cast<std::size_t>(options.averager->rank()));
    const std::size_t epoch = sampler->epoch_of(static_cast<std::size_t>(batch_step));
    std::vector<std::optional<TrainingExample>> loaded(indices.size());
    std::vector<std::optional<catalog::RunProblem>> problems(indices.size());
    tbb::task_arena arena(recipe.loader_threads);
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, indices.size(), [&](std::size_t i) {
        try {
          loaded[i] = load_example(indices[i], epoch);
        } catch (const core::FileError& error) {
          problems[i] = catalog::RunProblem{error.path().string(), error.problem()};
        }
      });
    });
    // A sample that cannot be read is left out of its batch and recorded; the run goes on.
    std::vector<TrainingExample> examples;
    for (std::size_t i = 0; i < indices.size(); ++i) {
      if (loaded[i]) examples.push_back(std::move(*loaded[i]));
      if (problems[i]) {
        std::lock_guard lock(problems_mutex);
        failed_examples.push_back(*problems[i]);
      }
    }
    if (examples.empty())
      throw core::FileError(problems.front()->path,
                            problems.front()->problem + " (every sample of a batch failed)");
    return to_device(collate(examples), device);
  }

  // Records and reports the samples that failed since the last call.
  void flush_problems() {
    std::vector<catalog::RunProblem> fresh;
    {
      std::lock_guard lock(problems_mutex);
      fresh.assign(failed_examples.begin() + static_cast<std::ptrdiff_t>(reported_problems),
                   failed_examples.end());
      reported_problems = failed_examples.size();
    }
    for (const catalog::RunProblem& problem : fresh) {
      if (options.log && !options.quiet)
        *options.log << "\nskipped " << problem.path << ": " << problem.problem << '\n';
      if (catalog && options.run_id > 0)
        catalog->record_problem(options.run_id, problem.path, problem.problem);
    }
  }

  // Back-propagates `loss`, averages the gradients over the processes, clips and steps, unless
  // the loss says to skip the batch.
  BatchLoss update(BatchLoss loss) {
    if (loss.skipped) return loss;
    // Gradients start undefined, so that a defined one after backward says the loss reached it.
    for (auto& [name, parameter] : parameters) parameter.mutable_grad().reset();
    (loss_scale ? loss.total * loss_scale->scale() : loss.total).backward();
    std::vector<torch::Tensor> gradients;
    std::set<std::string> reached;
    for (auto& [name, parameter] : parameters) {
      // A parameter the loss reaches trains its module (the same graph on every process); one it
      // does not reach still takes part in the all-reduce.
      if (parameter.grad().defined())
        reached.insert(module_of.at(name));
      else
        parameter.mutable_grad() = torch::zeros_like(parameter);
      gradients.push_back(parameter.grad());
    }
    for (const std::string& module : reached)
      model::mark_trained(modules, module, training_step_name(recipe.step), recipe.name);
    options.averager->average(gradients);
    // fp16: a step whose scaled gradients overflowed is skipped, with a smaller scale.
    const bool finite = !loss_scale || loss_scale->unscale(gradients);
    if (loss_scale) loss_scale->update(finite);
    if (!finite) return loss;
    if (recipe.schedule.clip > 0) {
      std::vector<torch::Tensor> tensors;
      for (const auto& [name, parameter] : parameters) tensors.push_back(parameter);
      torch::nn::utils::clip_grad_norm_(tensors, recipe.schedule.clip);
    }
    optimizer->step();
    return loss;
  }

  TrainingStatus status(const std::string& state, double eta_s) const {
    TrainingStatus current;
    current.name = recipe.name;
    current.step_kind = training_step_name(recipe.step);
    current.state = state;
    current.step = step;
    current.steps = recipe.schedule.steps;
    current.loss = last_loss;
    current.lr = one_cycle_learning_rate(recipe.schedule.one_cycle(), std::max(0, step - 1));
    current.samples_per_s = samples_per_s;
    current.eta_s = eta_s;
    current.validation = validation;
    current.skipped_examples = skipped_examples();
    current.modules = modules;
    current.ground_truth_depth_renditions = ground_truth_depth;
    if (fs::exists(out_dir / "last.ckpt"))
      current.last_checkpoint = (out_dir / "last.ckpt").string();
    return current;
  }

  void write_status(const TrainingStatus& value) const {
    if (writes())
      core::write_file_atomically(out_dir / "status.json", to_json(value).dump(2) + "\n");
  }

  // Data first: a catalog without what the step needs fails before any network is built.
  void open_training_sets() {
    TrainingSelection selection = training_selection(recipe);
    for (const fs::path& path : recipe.data.catalogs) {
      std::error_code ec;
      if (!fs::is_regular_file(path, ec)) throw core::FileError(path, "no such catalog");
      catalog::Catalog source(path);
      offsets.push_back(size());
      sets.push_back(std::make_unique<TrainingSet>(source, selection));
      selection.adds_mixed_datasets = false;  // the first catalog gives the mix
      refuse_labelled_inputs(recipe, *sets.back(), path);
      const cv::Size smallest_here = sets.back()->smallest_size();
      smallest.width = std::min(smallest.width, smallest_here.width);
      smallest.height = std::min(smallest.height, smallest_here.height);
    }
    try {
      sampler =
          std::make_unique<EpochSampler>(size(), mix_seed(recipe.seed, 0x5A3D1E),
                                         static_cast<std::size_t>(recipe.schedule.batch_size),
                                         static_cast<std::size_t>(options.averager->world_size()));
    } catch (const std::invalid_argument& error) {
      throw core::FileError(recipe.data.catalogs.front(), error.what());
    }
  }

  // What the network will have seen: its own samples, and through its start and its teacher
  // theirs (a distilled network has learnt from the teacher's training frames too). Returns the
  // renditions drawn from.
  std::size_t record_exposure(const StartingWeights* start, const StartingWeights* teacher) {
    std::size_t renditions = 0;
    for (const auto& set : sets) {
      const std::set<std::uint64_t> identities = set->frame_identities();
      drawn.insert(identities.begin(), identities.end());
      drawn_samples += set->sample_count();
      const std::set<std::uint64_t> heads = set->file_head_identities();
      exposure.file_heads.insert(heads.begin(), heads.end());
      ground_truth_depth += set->ground_truth_depth_renditions();
      renditions += set->renditions();
    }
    exposure.frames = drawn;
    exposure.runs.push_back(recipe.name + " (" + training_step_name(recipe.step) + ", " +
                            std::to_string(drawn_samples) + " samples)");
    if (start) exposure.add(start->exposure);
    if (teacher) exposure.add(teacher->exposure);
    return renditions;
  }

  void describe_start(const StartingWeights* teacher, std::size_t renditions) const {
    if (!options.log || !writes()) return;
    *options.log << "samples: " << drawn_samples << " drawn from";
    for (const fs::path& path : recipe.data.catalogs) *options.log << " " << path.string();
    if (!recipe.data.sequences.empty())
      *options.log << " (" << recipe.data.sequences.size() << " sequences selected)";
    if (!recipe.data.exclude_sequences.empty())
      *options.log << " (" << recipe.data.exclude_sequences.size() << " sequences excluded)";
    if (drawn.size() < drawn_samples)
      *options.log << " (" << drawn.size() << " distinct frames: some samples show the same image)";
    if (exposure.frames.size() > drawn.size())
      *options.log << "; " << exposure.frames.size()
                   << " with those its start and teacher were trained on";
    *options.log << "\n";
    for (const auto& [dataset, repeat] : recipe.data.mixed_datasets) {
      std::size_t examples = 0;
      for (const auto& set : sets)
        if (auto found = set->mixed_examples().find(dataset); found != set->mixed_examples().end())
          examples += found->second;
      *options.log << "mix: " << dataset << " x " << repeat << ", " << examples
                   << " examples an epoch, each its own pair as the adverse input\n";
    }
    if (smallest.width < recipe.data.crop_width || smallest.height < recipe.data.crop_height)
      *options.log << "crop " << recipe.data.crop_width << "x" << recipe.data.crop_height
                   << ": larger than the smallest images (" << smallest.width << " wide, "
                   << smallest.height
                   << " high), which are padded to it at the top and "
                      "right (edge pixels, unknown disparity), as the released transforms pad\n";
    if (ground_truth_depth > 0)
      *options.log << "warning: " << ground_truth_depth << " of the " << renditions
                   << " renditions drawn from were made with the ground truth as depth "
                      "(rose-synth run --depth gt): their fog, rain and lights carry the "
                      "labels' depth into these inputs; synthesise them with --depth sgbm (or "
                      "another predictor) for inputs without labels\n";
    *options.log << "weights: " << model::describe_provenance(modules) << "\n";
    if (teacher)
      *options.log << "teacher: " << start_kind_name(teacher->kind) << " " << teacher->path.string()
                   << "\n";
  }

  void build_optimizer() {
    parameters = trainable_parameters(*network);
    for (const auto& [name, parameter] : parameters)
      module_of[name] = name.substr(0, name.find('.'));
    std::vector<torch::Tensor> tensors;
    for (const auto& [name, parameter] : parameters) tensors.push_back(parameter);
    optimizer = std::make_unique<torch::optim::AdamW>(
        tensors, torch::optim::AdamWOptions(recipe.schedule.lr)
                     .betas({0.9, 0.999})
                     .eps(1e-8)
                     .weight_decay(recipe.schedule.weight_decay));
  }

  // A resumed run takes back its optimiser's state, its step, fp16's loss scale and its last
  // validation (the network's weights and provenance: build_training_network).
  void restore(const ResumePlan& plan) {
    restore_adamw_state(*optimizer, parameters, plan.checkpoint->optimizer, *plan.from);
    step = static_cast<int>(plan.state->record.step);
    if (loss_scale && plan.state->loss_scale) loss_scale = plan.state->loss_scale;
    validation = plan.state->validation;
  }

  // Returns the weights hash of the checkpoint written (empty when this process writes none).
  std::string save(const TrainingStatus& current_status) {
    if (!writes()) return {};
    model::Checkpoint checkpoint;
    checkpoint.network = "rose";
    checkpoint.config = model::to_json(network->config());
    checkpoint.weights = model::state_dict_of(*network);
    checkpoint.optimizer = adamw_state(*optimizer, parameters);
    TrainingState state;
    state.record.step = step;
    state.record.modules = modules;
    state.record.seen = exposure;
    state.recipe = recipe.to_json();
    state.validation = validation;
    state.status = current_status;
    state.loss_scale = loss_scale;
    checkpoint.training = to_json(state);
    const fs::path file = step_checkpoint(out_dir, step);
    fs::create_directories(file.parent_path());
    const std::string weights = model::save_checkpoint(file, checkpoint);
    // last.ckpt: a hard link to the newest, swapped in by rename so that it is never half there.
    const fs::path last = out_dir / "last.ckpt";
    const fs::path temporary = out_dir / ".last.ckpt.tmp";
    core::require_renamable_destination(last);
    std::error_code ec, ignored;
    fs::remove(temporary, ignored);
    fs::create_hard_link(file, temporary, ec);
    if (ec) {
      ec.clear();
      fs::copy_file(file, temporary, fs::copy_options::overwrite_existing, ec);
    }
    if (!ec) fs::rename(temporary, last, ec);
    if (ec) {
      fs::remove(temporary, ignored);
      throw core::FileError(
          last, "cannot make it the newest checkpoint " + file.string() + ": " + ec.message());
    }
    return weights;
  }
};

Trainer::Trainer(TrainingRecipe recipe, fs::path out_dir, TrainerOptions options)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.recipe = std::move(recipe);
  s.out_dir = fs::weakly_canonical(fs::absolute(out_dir));
  s.options = std::move(options);
  if (!s.options.averager) s.options.averager = std::make_shared<LocalAverager>();
  const TrainingRecipe& r = s.recipe;
  torchscript::set_torch_threads(r.threads);
  // Before any data is read: a device or precision this build cannot give fails at once.
  s.device = torchscript::compute_device(r.device, "device");
  torchscript::require_precision_runs_on(r.precision, s.device, "precision");
  if (r.precision == torchscript::Precision::kFp16) s.loss_scale = LossScale();
  s.open_training_sets();

  // One writer per folder: a second run into it would interleave checkpoints.
  if (s.writes()) s.hold_folder_lock();

  if (s.writes()) {
    const std::size_t stale = core::remove_stale_temporaries(s.out_dir);
    if (stale > 0 && s.options.log)
      *s.options.log << "removed " << stale << " temporary file" << (stale == 1 ? "" : "s")
                     << " of killed writes in " << s.out_dir.string() << "\n";
  }

  // The run to resume, if the folder has one of this recipe.
  const ResumePlan plan = find_resume_checkpoint(s.out_dir);
  if (s.options.log)
    for (const std::string& note : plan.notes) *s.options.log << note << "\n";
  require_same_run(plan, r, s.out_dir);
  std::optional<StartingWeights> start, teacher;
  if (r.teacher) teacher = read_starting_weights(*r.teacher, "teacher");
  if (r.init)
    start = read_starting_weights(*r.init, "init");
  else if (teacher && teacher->whole_network())
    start = teacher;  // the student starts from it
  const std::size_t renditions =
      s.record_exposure(start ? &*start : nullptr, teacher ? &*teacher : nullptr);
  const model::RoseConfig config =
      training_network_config(r, start ? &*start : nullptr, teacher ? &*teacher : nullptr);
  TrainingNetwork built = build_training_network(r, config, plan, start ? &*start : nullptr);
  s.network = built.network;
  s.modules = std::move(built.modules);
  if (s.options.log && s.writes())
    for (const std::string& note : built.notes) *s.options.log << note << "\n";
  DisparityLabeller labeller;
  if (teacher) labeller = load_teacher(*teacher, config, r.schedule.train_iterations, s.device);
  // Loaded on the CPU, trained where the recipe says; checkpoints come back to the CPU.
  s.network->to(s.device);
  s.describe_start(teacher ? &*teacher : nullptr, renditions);
  s.build_optimizer();
  if (plan.checkpoint) s.restore(plan);
  // The naive baseline adds no module: AFEM runs in it only when something trained it before.
  s.objective = std::make_unique<TrainingObjective>(
      r, s.network, labeller, !model::has_initial_weights(s.modules, "enhance_block"));

  if (s.writes()) {
    fs::create_directories(s.out_dir);
    s.catalog = std::make_unique<catalog::Catalog>(r.data.catalogs.front());
    s.catalog->require_writable();
    s.log = std::make_unique<catalog::TrainingLog>(*s.catalog);
    s.training_run = s.log->open_run(s.out_dir, r.name, training_step_name(r.step), r.to_json(),
                                     s.options.run_id);
    s.log->record_samples(s.training_run, s.drawn);
  }
}

Trainer::~Trainer() = default;

int Trainer::start_step() const { return state_->step; }

TrainingStatus Trainer::run() {
  State& s = *state_;
  const TrainingRecipe& r = s.recipe;
  const int total = r.schedule.steps;
  std::unique_ptr<core::Progress> progress;
  if (s.options.log && s.writes())
    progress = std::make_unique<core::Progress>(
        r.name + " (" + training_step_name(r.step) + ")", static_cast<std::size_t>(total),
        *s.options.log, s.options.quiet, static_cast<std::size_t>(std::min(s.step, total)));
  std::vector<catalog::LoggedStep> pending;
  std::vector<catalog::LoggedCheckpoint> pending_checkpoints;
  // Another writer may hold the catalog past its busy timeout (a long synthesis transaction): the
  // steps stay pending and the run goes on; the last flush waits a bounded while for it.
  bool told_busy = false;
  const auto flush_log = [&](bool last) {
    for (int attempt = 1; s.log && !(pending.empty() && pending_checkpoints.empty()); ++attempt) {
      try {
        s.log->record_steps(s.training_run, pending, pending_checkpoints);
      } catch (const catalog::CatalogBusyError&) {
        if (!told_busy && s.options.log)
          *s.options.log << "\nthe catalog " << s.catalog->path().string()
                         << " is busy (another writer holds it); training goes on and logs "
                            "its steps when it is free\n";
        told_busy = true;
        if (!last) return;
        if (attempt == kLastFlushAttempts)
          throw core::FileError(s.catalog->path(),
                                "busy for " + std::to_string(kLastFlushAttempts) +
                                    " waits: the last " + std::to_string(pending.size()) +
                                    " steps are not in its training log (the checkpoint and "
                                    "status.json have the weights and the state)");
        continue;
      }
      pending.clear();
      pending_checkpoints.clear();
    }
    pending.clear();
    pending_checkpoints.clear();
  };
  const auto started = std::chrono::steady_clock::now();
  int done_here = 0;
  const auto eta = [&] {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return done_here > 0 ? elapsed / done_here * (total - s.step) : 0.0;
  };
  // Stops the run with `error`: the last good checkpoint stays, and status.json says why (when it
  // can be written at all, on a full disk: the error reaches the user either way).
  const auto stop = [&](const auto& error) {
    TrainingStatus stopped = s.status("stopped", eta());
    stopped.reason = error.what();
    try {
      s.write_status(stopped);
    } catch (const std::exception&) {
    }
    throw error;
  };

  std::future<TrainingBatch> next;
  if (s.step < total)
    next = std::async(std::launch::async, [&s, step = s.step] { return s.load_batch(step); });
  while (s.step < total && (s.options.stop_after == 0 || done_here < s.options.stop_after)) {
    const auto step_start = std::chrono::steady_clock::now();
    TrainingBatch batch = next.get();
    s.flush_problems();
    if (s.step + 1 < total)
      next = std::async(std::launch::async, [&s, step = s.step + 1] { return s.load_batch(step); });

    const double lr = one_cycle_learning_rate(r.schedule.one_cycle(), s.step);
    for (auto& group : s.optimizer->param_groups())
      static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
    s.network->train();
    freeze_batch_norm_except(*s.network, r.schedule.batch_statistics);
    // The forwards under the recipe's autocast; every backward outside it (Trainer::State::update).
    const auto forward = [&](const std::function<BatchLoss()>& compute) {
      const torchscript::AutocastScope autocast(s.device, r.precision);
      return compute();
    };
    BatchLoss loss = s.update(forward([&] { return (*s.objective)(batch, s.step); }));
    // A second update of the same batch (the released step 1), logged as one step.
    for (std::function<BatchLoss()> follow_up = loss.next; follow_up;) {
      BatchLoss more = s.update(forward(follow_up));
      loss.total = loss.total + more.total;
      loss.terms.insert(more.terms.begin(), more.terms.end());
      follow_up = more.next;
    }
    ++s.step;
    ++done_here;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count();
    s.last_loss = loss.total.item<double>();
    if (!std::isfinite(s.last_loss))
      stop(DivergedError("step " + std::to_string(s.step) + ": the loss is not finite (" +
                         std::to_string(s.last_loss) + "); the run stopped (the last checkpoint " +
                         "is kept; a lower lr or clip may help)"));
    s.samples_per_s =
        seconds > 0 ? static_cast<double>(batch.size() * s.options.averager->world_size()) / seconds
                    : 0;
    catalog::LoggedStep logged{s.step, s.last_loss, lr, s.samples_per_s, loss.skipped, loss.terms};
    pending.push_back(logged);
    if (progress) {
      progress->set_note(format_terms(loss) + (loss.skipped ? " (skipped)" : ""));
      progress->advance();
    }

    const bool last_step = s.step == total;
    if (r.validate_every > 0 && (s.step % r.validate_every == 0 || last_step) &&
        s.options.validate && s.writes()) {
      s.network->eval();
      const bool enhance = !model::has_initial_weights(s.modules, "enhance_block");
      const std::vector<catalog::ValidationScore> scores =
          s.options.validate(s.network.ptr(), enhance);
      ValidationRecord record;
      record.step = s.step;
      for (const catalog::ValidationScore& score : scores)
        record.splits[score.label] =
            SplitScore{static_cast<int>(score.pairs), score.epe, score.bad_3};
      record.modules_run = model::modules_run(*s.network, enhance);
      s.validation = std::move(record);
      if (s.log) s.log->record_validation(s.training_run, s.step, scores);
    }
    if (s.step % r.log_every == 0 || last_step) {
      flush_log(false);
      s.write_status(s.status("running", eta()));
    }
    if (s.step % r.checkpoint_every == 0 || last_step) {
      flush_log(false);
      const std::string unfinite = non_finite_parameter(*s.network);
      if (!unfinite.empty())
        stop(DivergedError("step " + std::to_string(s.step) + ": the weights of " + unfinite +
                           " are not finite; the run stopped before writing them (the last "
                           "checkpoint is kept; a lower lr or clip may help)"));
      try {
        const std::string weights = s.save(s.status("running", eta()));
        if (!weights.empty()) pending_checkpoints.push_back({s.step, weights});
      } catch (const core::FileError& error) {
        stop(error);
      }
    }
  }
  if (next.valid()) next.wait();
  flush_log(true);
  if (progress) progress->finish();
  const TrainingStatus final_status = s.status(s.step >= total ? "finished" : "stopped", eta());
  s.write_status(final_status);
  return final_status;
}

}  // namespace rose::train
