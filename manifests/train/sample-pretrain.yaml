# Supervised pre-training on the clear pairs of the built-in sample, the stand-in for SceneFlow:
# the small network, a few minutes on 2 cores. Give the catalog with --set catalog=PATH
# (rose-synth sample -> rose-synth index --dataset kitti2015).
name: sample-pretrain
step: pretrain
catalog: null
dataset: kitti2015
split: training
crop: [320, 96]
network: small
foundation: random   # the small network's ViT has no published weights
steps: 150
batch_size: 2
lr: 4.0e-4
weight_decay: 1.0e-5
warmup_fraction: 0.05
clip: 1.0
train_iterations: 6
validation_iterations: 12
checkpoint_every: 50
validate_every: 50
validation_pairs: 2
threads: 2
seed: 1
augment:
  color_target: clear     # the asymmetric augmentation of the pre-training
  occlusion: 0.5
loss:
  gamma: 0.9
  max_disparity: 192
