# Supervised pre-training of the released variant on the built-in sample: as the released
# main_stereo.py, the network without AFEM (enhancement=False), colour operations at p 0.5,
# vertical flips at p 0.5, one occluding box on the right view at p 0.5, gradient norm 0.99, the
# linear anneal; the
# sample's scale otherwise (crop, batch, steps, lr and seed as sample-pretrain, so that only the
# method differs). The start of sample-self-released / sample-distill-released, which add AFEM.
name: sample-pretrain-released
extends: sample-pretrain
network: small-released-without-afem
clip: 0.99
anneal: linear   # OneCycleLR's anneal_strategy='linear'
batch_statistics: [all]   # model.train() without freeze_bn
augment:
  color_probability: 0.5
  vertical_flip: 0.5
