# Supervised pre-training as the released main_stereo.py runs it (its argparse defaults, file:line
# in docs/training.md "The released scripts, key by key"): the network without AFEM, 832x320
# crops, 10k steps, batch 1, lr 2e-4 with a 2 % warm-up, gradient norm 0.99, seed 326, colour
# operations at p 0.5 on the trained pair, vertical flips at p 0.5 and one occluding box on the
# right view at p 0.5, the schedule annealed linearly over 10k + 100 steps (OneCycleLR's
# anneal_strategy='linear', num_steps + 100). What the toolkit does not reproduce: fp16 autocast
# (precision: fp16 needs CUDA).
# --set catalog=PATH (rose-synth index --dataset sceneflow).
name: sceneflow-pretrain-released
step: pretrain
catalog: null
dataset: sceneflow
split: train
crop: [832, 320]
network: paper-released-without-afem
# Depth Anything V2 ViT-B as downloaded (docs/training.md, "Foundation weights"); the run is
# refused without it: --set foundation=PATH/depth_anything_v2_vitb.pth
foundation: null
steps: 10000
batch_size: 1
lr: 2.0e-4
weight_decay: 1.0e-5
warmup_fraction: 0.02
anneal: linear
schedule_extra_steps: 100   # OneCycleLR(..., num_steps + 100): it stops short of the floor
clip: 0.99
train_iterations: 16
validation_iterations: 24
checkpoint_every: 200
validate_every: 0
threads: 0
seed: 326
batch_statistics: [all]
augment:
  color_target: clear
  color_probability: 0.5
  vertical_flip: 0.5
  occlusion: 0.5
  occlusion_sides: [50, 100]
loss:
  gamma: 0.9
  max_disparity: 192
