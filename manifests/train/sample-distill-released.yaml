# Step 2 as the released main_stereo_pseudo.py means it, at the sample's scale (as
# sample-distill otherwise): the student on the clear and the adverse pair in one batch, smooth
# L1 to the teacher's disparity over its range (0, max disparity), batches whose left-right check
# at 5 px keeps under 10 % skipped, every BatchNorm on batch statistics, weight decay 1e-4, and step 1's data
# pipeline (the clear pair as the adverse input a quarter of the time, vertical flips at p 0.5,
# the grid mask on every left image, the right view's box at p 0.5).
# --set catalog=PATH --set teacher=runs/sample-self-released/last.ckpt
name: sample-distill-released
step: distill
catalog: null
dataset: kitti2015
split: training
network: small-released   # AFEM on every pass (the released forwards never pass clear=True); added
                          # to a start without it (the released pre-training) from its initial weights
weathers: [night, fog, rain]
clear_as_adverse_probability: 0.25
crop: [320, 96]
steps: 60
batch_size: 2
lr: 1.0e-4
weight_decay: 1.0e-4
warmup_fraction: 0.05
clip: 0.99
train_iterations: 6
validation_iterations: 12
checkpoint_every: 20
validate_every: 30
validation_pairs: 2
threads: 2
seed: 1
batch_statistics: [all]
augment:
  color_target: adverse
  color_probability: 0.5
  vertical_flip: 0.5
  grid_mask: 1.0
  grid_cell_size: 4
  grid_cell_fraction: 0.1
  occlusion: 0.5
loss:
  consistency_mean: all   # L_dc / L_kd over every pixel: the paper's 1/N and the released
                          # smooth_l1(D * M, D_t * M) (reduction mean), not over the mask
  tau: 5
  min_valid_fraction: 0.10
  student_sees_both: true
  distillation_range_mask: true   # the loss mask is the teacher's (0, max_disp) range
  consistency_penalty: smooth_l1
