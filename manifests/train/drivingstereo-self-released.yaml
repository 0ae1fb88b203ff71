# Step 1 as the released main_stereo_unp.py means it on DrivingStereo, key by key from its
# argparse defaults and its data pipeline (docs/training.md, "The released scripts, key by
# key"): 832x320 crops, 10k steps, batch 12, lr 2e-5, gradient norm 0.99, 16 iterations (its
# validation, too, runs 16: --validate_iters is never passed), max disparity 128, seed 326; the
# clear pair as the "adverse" input a quarter of the time (its loader draws among clear, night,
# foggy, rainy); colour operations at p 0.5 on the adverse copy, vertical flips at p 0.5, the
# grid mask on every left image (4 px cells, 10 %), one occluding box on the right view at p 0.5;
# the released loss balance of sample-self-released, L_fc 0.1 (L + R) (feature_weight 0.2 of the
# two views' mean). It reads the ground truth for its consistency mask, as the script does.
# Virtual KITTI 2 twice in every epoch, as the script's loader adds it (datasets.py, `2 *
# VKITTI2`): every variation, each pair its own adverse input; index it into the same catalog
# (rose-synth index --db CATALOG --dataset vkitti2 --root DIR) or --set mix.vkitti2=0. Not
# reproduced: its fp16 autocast (CUDA only) and its scheduler stepped twice per step (a defect:
# it stops the script halfway).
# --set catalog=PATH --set init=runs/sceneflow-pretrain-released/last.ckpt
name: drivingstereo-self-released
step: self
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
batch_size: 12
lr: 2.0e-5
weight_decay: 1.0e-5
warmup_fraction: 0.05
schedule_extra_steps: 10   # OneCycleLR(..., num_steps + 10)
clip: 0.99
train_iterations: 16
validation_iterations: 16
validation_split: [sunny, foggy, rainy]
validation_pairs: 200
checkpoint_every: 200
validate_every: 1000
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
  max_disparity: 128
  photometric_weight: 2
  photometric_penalty: sqrt
  ssim_window: gaussian11
  photometric_on_adverse: true
  imagenet_loss_images: true
  smoothness_weight: 10
  smoothness_scale: released   # the released code's D/20
  smoothness_by_weight_sum: true
  bidirectional: true
  upsampling_temperature: true
  tau: 1.5
  min_valid_fraction: 0.15
  separate_consistency_update: true
  consistency_ground_truth_mask: true
  feature_distance: smooth_l1
  feature_weight: 0.2   # 0.1 (L + R) = 0.2 of the mean of the two views
  consistency_penalty: smooth_l1
  disparity_weight: 1
