# Step 2 as the released main_stereo_pseudo.py means it on DrivingStereo, key by key
# (docs/training.md, "The released scripts, key by key"): 832x320 crops, 10k steps, batch 8
# (the student sees the clear and the adverse pair in one batch: 16), lr 4e-4, weight decay
# 1e-4, gradient norm 0.99, 16 iterations, max disparity 192, seed 326; smooth L1 to the
# teacher's disparity, batches whose left-right check at 5 px keeps under 10 % skipped, every
# BatchNorm on batch statistics; step 1's data pipeline (clear as adverse a quarter of the time,
# colour at p 0.5, vertical flips, the grid mask on every left image, the right view's box).
# L_kd over the teacher's disparity range (0, 192), the check deciding only the skip. Virtual KITTI
# 2 twice in every epoch, as step 1 (index it into the same catalog, or --set mix.vkitti2=0). Not
# reproduced: fp16 autocast (CUDA only).
# --set catalog=PATH --set teacher=runs/drivingstereo-self-released/last.ckpt
name: drivingstereo-distill-released
step: distill
catalog: null
dataset: drivingstereo
split: train
network: paper-released   # AFEM on every pass (the released forwards never pass clear=True); added
                          # to a start without it (the released pre-training) from its initial weights
sequences: good_visibility   # the paper's 84,665 good-visibility pairs (manifests/datasets/drivingstereo.yaml)
weathers: [night, fog, rain]
clear_as_adverse_probability: 0.25
mix:
  vkitti2: 2   # + 2 x Virtual KITTI 2, its pairs as they are (datasets.py: robust_drivingstereo)
crop: [832, 320]
steps: 10000
batch_size: 8
lr: 4.0e-4
weight_decay: 1.0e-4
warmup_fraction: 0.05
schedule_extra_steps: 10   # OneCycleLR(..., num_steps + 10)
clip: 0.99
train_iterations: 16
validation_iterations: 16
validation_split: [sunny, foggy, rainy]
validation_pairs: 200
checkpoint_every: 1000
validate_every: 2000
threads: 0
seed: 326
batch_statistics: [all]
augment:
  color_target: adverse
  color_probability: 0.5
  vertical_flip: 0.5
  grid_mask: 1.0
  grid_cell_size: 4
  grid_cell_fraction: 0.1
  occlusion: 0.5
  occlusion_sides: [50, 100]
loss:
  consistency_mean: all   # L_dc / L_kd over every pixel: the paper's 1/N and the released
                          # smooth_l1(D * M, D_t * M) (reduction mean), not over the mask
  max_disparity: 192
  tau: 5
  min_valid_fraction: 0.10
  student_sees_both: true
  distillation_range_mask: true   # the loss mask is the teacher's (0, max_disp) range
  consistency_penalty: smooth_l1
