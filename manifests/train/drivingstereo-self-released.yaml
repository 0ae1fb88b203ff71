# Step 1 as the released main_stereo_unp.py means it on DrivingStereo (its defaults: lr 2e-5,
# batch 12, 16 iterations, clip 0.99, max disparity 128) with the released loss balance and
# choices of sample-self-released (docs/training.md, "The released code's balance"). It reads the
# ground truth for its consistency mask, as the script does. The network comes from its init.
# --set catalog=PATH --set init=runs/sceneflow-pretrain-released/last.ckpt
name: drivingstereo-self-released
step: self
catalog: null
dataset: drivingstereo
split: train
sequences: good_visibility   # the paper's 84,665 good-visibility pairs (manifests/datasets/drivingstereo.yaml)
weathers: [night, fog, rain]
crop: [832, 384]
steps: 20000
batch_size: 12
lr: 2.0e-5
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
loss:
  max_disparity: 128
  photometric_weight: 2
  photometric_penalty: sqrt
  ssim_window: gaussian11
  photometric_on_adverse: true
  imagenet_loss_images: true
  smoothness_weight: 10
  smoothness_scale: 0.05
  smoothness_by_weight_sum: true
  bidirectional: true
  upsampling_temperature: true
  tau: 1.5
  min_valid_fraction: 0.15
  separate_consistency_update: true
  consistency_ground_truth_mask: true
  feature_distance: smooth_l1
  feature_weight: 0.1
  consistency_penalty: smooth_l1
  disparity_weight: 1
