# Step 2 as the released main_stereo_pseudo.py means it on DrivingStereo (its defaults: lr 4e-4,
# batch 8): the student on the clear and the adverse pair in one batch, smooth L1 to the
# teacher's disparity under its left-right check at 5 px, batches whose mask keeps under 10 %
# skipped, every BatchNorm on batch statistics, colour operations at p 0.5, asymmetric occlusion.
# --set catalog=PATH --set teacher=runs/drivingstereo-self-released/last.ckpt
name: drivingstereo-distill-released
step: distill
catalog: null
dataset: drivingstereo
split: train
sequences: good_visibility   # the paper's 84,665 good-visibility pairs (manifests/datasets/drivingstereo.yaml)
weathers: [night, fog, rain]
crop: [832, 384]
steps: 20000
batch_size: 8
lr: 4.0e-4
weight_decay: 1.0e-5
warmup_fraction: 0.05
clip: 0.99
train_iterations: 16
validation_iterations: 24
validation_split: [sunny, foggy, rainy]
validation_pairs: 200
checkpoint_every: 1000
validate_every: 2000
threads: 0
seed: 1
batch_statistics: [all]
augment:
  color_target: adverse
  color_probability: 0.5
  occlusion: 0.5
loss:
  max_disparity: 128
  tau: 5
  min_valid_fraction: 0.10
  student_sees_both: true
  consistency_penalty: smooth_l1
