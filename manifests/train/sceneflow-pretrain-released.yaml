# Supervised pre-training as the released main_stereo.py runs it: the released variant, so AFEM
# trains on the clear SceneFlow pairs, every BatchNorm on batch statistics, colour operations at
# p 0.5; otherwise sceneflow-pretrain. The start of drivingstereo-self-released.
# --set catalog=PATH (rose-synth index --dataset sceneflow).
name: sceneflow-pretrain-released
step: pretrain
catalog: null
dataset: sceneflow
split: train
crop: [832, 384]
network: paper-released
# Depth Anything V2 ViT-B as downloaded (docs/training.md, "Foundation weights"); the run is
# refused without it: --set foundation=PATH/depth_anything_v2_vitb.pth
foundation: null
steps: 20000
batch_size: 32
lr: 2.0e-4
weight_decay: 1.0e-5
warmup_fraction: 0.05
clip: 1.0
train_iterations: 16
validation_iterations: 32
checkpoint_every: 1000
validate_every: 0
threads: 0
seed: 1
batch_statistics: [all]
augment:
  color_target: clear
  color_probability: 0.5
  occlusion: 0.5
loss:
  gamma: 0.9
  max_disparity: 192
