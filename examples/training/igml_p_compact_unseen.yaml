# Third stage of IGML-P (issue 22): the shipped two-stage igml_p.pt meta-trained further on the
# default dataset's 150-task train split (the 14 seen families plus 60 procedural assemblies whose
# designated part is drawn at random, half of the examples in varied looks), five support images
# per task, validated on val_unseen (4 families that no training task uses), never on the unseen
# test splits. Weights of every 100th step from step 5 000 on are averaged into final.pt.
# It starts from the two-stage model, which the three-stage one has replaced in the repository:
#   git show 6afcd79:plugins/policy/igml/models/igml_p.pt > build-igml/train/igml_p_stage2_6afcd79.pt
#   fewgrasp dataset generate examples/datasets/default.yaml --out build-igml/datasets/default
#   fewgrasp train examples/training/igml_p_compact_unseen.yaml --threads 1   # 1 h 47 min beside other work (2026-12-18)
# Each validation's weights are kept in validated/step_N.pt (save_validated) to choose by val_unseen.
# Paths are relative to this file.
seed: 1
output: ../../build-igml/train/igml_p_compact_unseen
policy:
  plugin: igml_p
  params:
    backbone: compact
    input: rgbd
    branches: 2
    norm: none
    compact_channels: [16, 32, 64, 64]
    head_channels: 64
    inner_steps: 1
    inner_lr: 30.0           # ignored: the learned rates come from init_checkpoint
    adapt: head
    adaptive_kappa: 0.0      # IGML-P: positives only
    adaptive_alpha: 9.0
    adaptive_nu: 0.0
training:
  dataset: ../../build-igml/datasets/default
  init_checkpoint: ../../build-igml/train/igml_p_stage2_6afcd79.pt
  steps: 20000
  average_from: 5000       # every 100th step's weights from here on go into final.pt's mean
  average_every: 100
  support_shots: 5
  query_per_task: 4
  tasks_per_step: 1
  meta_lr: 0.0003
  second_order: true
  learn_inner_lr: true
  meta_kappa: 1.0
  meta_alpha: 9.0
  meta_nu: 9.0
  grad_clip: 10.0
  validation_split: val_unseen
  validation_tasks: 12     # the first 12 of its 24 tasks (72 query images), every family
  validation_shots: 5
  validate_every: 2500
  save_validated: true
  checkpoint_every: 500
  log_every: 10
