# Supervised pre-training of the released variant on the built-in sample: AFEM runs on every pass
# (the released main_stereo.py calls the network with clear=False), so the pre-training trains
# it. The start of sample-self-released / sample-distill-released; otherwise sample-pretrain.
name: sample-pretrain-released
step: pretrain
catalog: null
dataset: kitti2015
split: training
crop: [320, 96]
network: small-released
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
batch_statistics: [all]   # model.train() without freeze_bn
augment:
  color_target: clear
  color_probability: 0.5
  occlusion: 0.5
loss:
  gamma: 0.9
  max_disparity: 192
