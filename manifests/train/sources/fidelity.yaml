# What the paper and the released scripts say of each recipe setting, per step, with where they
# say it: `rose-train describe RECIPE` lays a recipe beside them, and docs/recipes.md is that
# output for every shipped recipe (tests/train/recipe_fidelity_test checks both).
#
# Per key (a key of the resolved recipe, dotted below a section: loss.tau, network.enhancement):
#   paper / paper_source        the paper's value and where (rose.tex line); absent: the paper is
#                               silent
#   released / released_source  the released script's value and where (file:line at 7138e6d)
#   toolkit                     why the paper-scale recipes of the toolkit's own reading differ
#                               from the paper here, on purpose
#   released_gap                why the *-released recipes cannot take the released value
# The photometric baseline takes step 1's rows: it is step 1's recipe with the losses changed.
sources:
  paper: "RoSe paper (shared/paper/rose.tex)"
  released: "cocowy1/RoSe-Robust-Self-supervised-Stereo-Matching-under-Adverse-Weather-Conditions at 7138e6d"

pretrain:
  crop: {paper: [832, 384], paper_source: "rose.tex:555-556", released: [832, 320], released_source: "main_stereo.py:57-58"}
  steps: {paper: 20000, paper_source: "rose.tex:546", released: 10000, released_source: "main_stereo.py:93"}
  batch_size: {paper: 32, paper_source: "rose.tex:546", released: 1, released_source: "main_stereo.py:65"}
  lr: {paper: 2.0e-4, paper_source: "rose.tex:546", released: 2.0e-4, released_source: "main_stereo.py:68"}
  weight_decay: {released: 1.0e-5, released_source: "main_stereo.py:69"}
  warmup_fraction: {released: 0.02, released_source: "main_stereo.py:271-272 (pct_start)"}
  anneal: {paper: cosine, paper_source: "rose.tex:558", released: linear, released_source: "main_stereo.py:271-272 (anneal_strategy='linear')"}
  schedule_extra_steps: {released: 100, released_source: "main_stereo.py:271 (OneCycleLR over num_steps + 100)", toolkit: "the schedule ends at the last step: the released scripts' extra steps leave their runs short of the rate's floor, a detail of their loop"}
  clip: {released: 0.99, released_source: "main_stereo.py:341-354"}
  train_iterations: {paper: 16, paper_source: "rose.tex:316", released: 16, released_source: "main_stereo.py:61"}
  validation_iterations: {released: 24, released_source: "main_stereo.py:60, 463"}
  seed: {released: 326, released_source: "main_stereo.py:70", toolkit: "a seed chooses draws, not the method: the recipes keep 1"}
  network.enhancement: {released: false, released_source: "main_stereo.py:116; README.md:149", toolkit: "the paper network keeps AFEM but does not run it until step 1 trains it (docs/training.md, Modules that nothing trained are not run)"}
  augment.vertical_flip: {released: 0.5, released_source: "transforms.py:167-184; datasets.py:995-1001"}
  augment.color_probability: {released: 0.5, released_source: "transforms.py:305-335"}
  augment.occlusion: {released: 0.5, released_source: "transforms.py:460-489"}
  augment.occlusion_sides: {released: [50, 100], released_source: "transforms.py:460-489 (randint(50, 100))"}
  loss.gamma: {released: 0.9, released_source: "main_stereo.py:314-321"}
  loss.max_disparity: {paper: 192, paper_source: "rose.tex:393", released: 192, released_source: "main_stereo.py:55, 298"}

self:
  crop: {paper: [832, 384], paper_source: "rose.tex:555-556", released: [832, 320], released_source: "main_stereo_unp.py:52-53"}
  steps: {paper: 20000, paper_source: "rose.tex:550", released: 10000, released_source: "main_stereo_unp.py:110"}
  batch_size: {paper: 16, paper_source: "rose.tex:550", released: 12, released_source: "main_stereo_unp.py:61"}
  lr: {paper: 2.0e-5, paper_source: "rose.tex:550", released: 2.0e-5, released_source: "main_stereo_unp.py:64"}
  weight_decay: {released: 1.0e-5, released_source: "main_stereo_unp.py:65"}
  warmup_fraction: {released: 0.05, released_source: "main_stereo_unp.py:478-485"}
  anneal: {paper: cosine, paper_source: "rose.tex:558", released: cosine, released_source: "main_stereo_unp.py:478-485"}
  schedule_extra_steps: {released: 10, released_source: "main_stereo_unp.py:478-485 (OneCycleLR over num_steps + 10)", toolkit: "the schedule ends at the last step: the released scripts' extra steps leave their runs short of the rate's floor, a detail of their loop"}
  clip: {released: 0.99, released_source: "main_stereo_unp.py:617, 712"}
  train_iterations: {paper: 16, paper_source: "rose.tex:316", released: 16, released_source: "main_stereo_unp.py:56"}
  validation_iterations: {released: 16, released_source: "main_stereo_unp.py:55, 799-819 (24 defined, never passed)"}
  seed: {released: 326, released_source: "main_stereo_unp.py:66", toolkit: "a seed chooses draws, not the method: the recipes keep 1"}
  clear_as_adverse_probability: {released: 0.25, released_source: "datasets.py:64-72"}
  mix: {paper: "{}", paper_source: "rose.tex:397, 406 (the Adverse-DrivingStereo / Adverse-MS2 training pairs alone)", released: "{vkitti2: 2}", released_source: "datasets.py:1060, 1093 (2 * VKITTI2 in the robust_drivingstereo and robust_MS2 stages)"}
  network.variant: {paper: paper, paper_source: "rose.tex:257", released: released, released_source: "robust_raft.py:204-206"}
  network.enhancement: {paper: true, paper_source: "rose.tex:257 (AFEM on the adverse branch)", released: true, released_source: "main_stereo_unp.py:92"}
  loss.consistency_mean: {paper: all, paper_source: "rose.tex:314 (the L1 norm of the masked difference)", released: all, released_source: "main_stereo_unp.py:671-672 (smooth_l1 of the masked maps, mean over every pixel)"}
  augment.vertical_flip: {released: 0.5, released_source: "transforms.py:167-184; datasets.py:1049-1056"}
  augment.color_probability: {released: 0.5, released_source: "transforms.py:305-335"}
  augment.grid_mask: {paper: 0, paper_source: "rose.tex:551 (step 1: colour and illumination changes only)", released: 1, released_source: "transforms.py:492-517"}
  augment.grid_cell_size: {released: 4, released_source: "transforms.py:492-517", toolkit: "no grid mask in the paper's step 1"}
  augment.grid_cell_fraction: {released: 0.1, released_source: "transforms.py:492-517"}
  augment.occlusion: {paper: 0, paper_source: "rose.tex:551 (step 1: colour and illumination changes only)", released: 0.5, released_source: "transforms.py:460-489"}
  loss.photometric_weight: {paper: 1, paper_source: "rose.tex:336-338", released: 2, released_source: "main_stereo_unp.py:487"}
  loss.smoothness_weight: {paper: 10, paper_source: "rose.tex:336-338", released: 10, released_source: "main_stereo_unp.py:487"}
  loss.smoothness_scale: {paper: 1, paper_source: "rose.tex:244-249 (D as it is)", released: 0.05, released_source: "self_supervised_loss.py:187-197 (D/20)", toolkit: "D / width: with D as it is, lambda_2 = 10 flattens a network's maps (docs/training.md, The drift)"}
  loss.photometric_penalty: {paper: l1, paper_source: "rose.tex:236-242", released: sqrt, released_source: "self_supervised_loss.py:153-159"}
  loss.ssim_window: {paper: gaussian11, paper_source: "rose.tex:236-242 (the SSIM of Wang et al.: 11x11 Gaussian, sigma 1.5)", released: gaussian11, released_source: "self_supervised_loss.py:29-93"}
  loss.feature_distance: {paper: cosine, paper_source: "rose.tex:304-307", released: smooth_l1, released_source: "main_stereo_unp.py:660"}
  loss.feature_weight: {paper: 1, paper_source: "rose.tex:336-338", released: 0.2, released_source: "main_stereo_unp.py:678 (0.1 (L + R): 0.2 of the views' mean)"}
  loss.disparity_weight: {paper: 1, paper_source: "rose.tex:336-338", released: 1, released_source: "main_stereo_unp.py:664-675"}
  loss.tau: {paper: 1, paper_source: "rose.tex:331", released: 1.5, released_source: "self_supervised_loss.py:238"}
  loss.min_valid_fraction: {released: 0.15, released_source: "main_stereo_unp.py:565-585"}

distill:
  crop: {paper: [832, 384], paper_source: "rose.tex:555-556", released: [832, 320], released_source: "main_stereo_pseudo.py:50-51"}
  steps: {paper: 20000, paper_source: "rose.tex:553", released: 10000, released_source: "main_stereo_pseudo.py:134"}
  batch_size: {paper: 16, paper_source: "rose.tex:553", released: 8, released_source: "main_stereo_pseudo.py:55 (the student sees 2 x 8)"}
  lr: {paper: 2.0e-4, paper_source: "rose.tex:553", released: 4.0e-4, released_source: "main_stereo_pseudo.py:58"}
  weight_decay: {released: 1.0e-4, released_source: "main_stereo_pseudo.py:59"}
  warmup_fraction: {released: 0.05, released_source: "main_stereo_pseudo.py:419-426"}
  anneal: {paper: cosine, paper_source: "rose.tex:558", released: cosine, released_source: "main_stereo_pseudo.py:419-426"}
  schedule_extra_steps: {released: 10, released_source: "main_stereo_pseudo.py:419-426 (OneCycleLR over num_steps + 10)", toolkit: "the schedule ends at the last step: the released scripts' extra steps leave their runs short of the rate's floor, a detail of their loop"}
  clip: {released: 0.99, released_source: "main_stereo_pseudo.py:588"}
  network.enhancement: {paper: true, paper_source: "rose.tex:552 (the student mirrors the teacher)", released: true, released_source: "main_stereo_pseudo.py:90, 205-206"}
  loss.consistency_mean: {paper: all, paper_source: "rose.tex:350 (1/N over the N pixels)", released: all, released_source: "main_stereo_pseudo.py:546-547 (smooth_l1 of the masked maps, mean over every pixel)"}
  train_iterations: {paper: 16, paper_source: "rose.tex:316", released: 16, released_source: "main_stereo_pseudo.py:531"}
  validation_iterations: {released: 16, released_source: "main_stereo_pseudo.py:93, 668-690 (24 defined, never passed)"}
  seed: {released: 326, released_source: "main_stereo_pseudo.py:60", toolkit: "a seed chooses draws, not the method: the recipes keep 1"}
  clear_as_adverse_probability: {released: 0.25, released_source: "datasets.py:64-72", toolkit: "the paper's mixed clear / adverse pairs (rose.tex:348) read as a draw per example at 0.5"}
  augment.vertical_flip: {released: 0.5, released_source: "transforms.py:167-184"}
  augment.color_probability: {released: 0.5, released_source: "transforms.py:305-335"}
  augment.grid_mask: {released: 1, released_source: "transforms.py:492-517"}
  augment.occlusion: {released: 0.5, released_source: "transforms.py:460-489"}
  loss.tau: {paper: 1, paper_source: "rose.tex:331, 346", released: 5, released_source: "main_stereo_pseudo.py:497"}
  loss.min_valid_fraction: {released: 0.1, released_source: "main_stereo_pseudo.py:500-517"}
  mix: {paper: "{}", paper_source: "rose.tex:397, 406 (the Adverse-DrivingStereo / Adverse-MS2 training pairs alone)", released: "{vkitti2: 2}", released_source: "datasets.py:1060, 1093 (2 * VKITTI2 in the robust_drivingstereo and robust_MS2 stages)"}
  loss.distillation_range_mask: {paper: false, paper_source: "rose.tex:346-350 (M_v, the geometric confidence mask)", released: true, released_source: "main_stereo_pseudo.py:487-489, 496-517, 533-547 (the teacher's range; the check at 5 px only skips batches)"}
  loss.student_sees_both: {released: true, released_source: "main_stereo_pseudo.py:524-525", toolkit: "the paper's mixed pairs are drawn per example (clear_as_adverse_probability)"}
  loss.consistency_penalty: {paper: l1, paper_source: "rose.tex:350-352", released: smooth_l1, released_source: "main_stereo_pseudo.py:539-549"}
  loss.max_disparity: {released: 192, released_source: "main_stereo_pseudo.py:94", toolkit: "the paper's range of each dataset (128 for DrivingStereo and MS2, rose.tex:401, 409; 192 elsewhere): in-training validation caps at it, as the suites do"}
