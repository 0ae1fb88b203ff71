# The naive baseline, (a), with the released balance: main_stereo_unp.py without its
# consistency update (photometric term weight 2 with a square-root penalty, 11x11 Gaussian SSIM,
# ImageNet-normalised images, smoothness divided by its edge weights, both views' terms, the
# softened training upsampling, every BatchNorm on batch statistics).
# --set catalog=PATH --set init=runs/sample-pretrain-released/last.ckpt
name: sample-photometric-released
step: photometric
catalog: null
dataset: kitti2015
split: training
weathers: [night, fog, rain]
crop: [320, 96]
steps: 60
batch_size: 2
lr: 1.0e-4
weight_decay: 1.0e-5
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
loss:
  photometric_weight: 2
  photometric_penalty: sqrt
  ssim_window: gaussian11
  imagenet_loss_images: true
  smoothness_weight: 10
  smoothness_scale: 0.05
  smoothness_by_weight_sum: true
  bidirectional: true
  upsampling_temperature: true
