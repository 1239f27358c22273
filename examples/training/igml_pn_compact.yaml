# Meta-training of the compact IGML-PN (learns from positives and negatives during fast adaptation).
# fewgrasp train examples/training/igml_pn_compact.yaml --threads 1     # 42 000 steps: 1 h 36 min on one core beside IGML-P (2026-12-16); alone with the trainer's prefetch thread about 43 min (61 ms a step, 2026-12-17)
# Paths are relative to this file. The dataset comes from
# fewgrasp dataset generate examples/datasets/default.yaml --out build-igml/datasets/default
seed: 1
output: ../../build-igml/train/igml_pn_compact
policy:
  plugin: igml_pn
  params:
    backbone: compact
    input: rgbd
    branches: 2
    norm: none
    compact_channels: [16, 32, 64, 64]
    head_channels: 64
    inner_steps: 1
    inner_lr: 30.0           # mean-reduced loss over 14112 cells: a useful first step needs a large rate (see docs/igml.md)
    adapt: head
    adaptive_kappa: 0.09     # IGML-PN: negatives weigh 1/100 of positives
    adaptive_alpha: 9.0
    adaptive_nu: 0.0
training:
  dataset: ../../build-igml/datasets/default
  steps: 42000            # the shipped igml_pn.pt is this run, in one go on the symmetric-label dataset (models/README.md)
  support_shots: 1
  query_per_task: 4
  tasks_per_step: 1
  meta_lr: 0.001
  meta_lr_milestones: [30000]   # then 1e-4: the last 10 000 steps settle the noisy single-task updates
  meta_lr_gamma: 0.1
  second_order: true
  learn_inner_lr: true
  meta_kappa: 1.0
  meta_alpha: 9.0
  meta_nu: 9.0
  grad_clip: 10.0
  validation_tasks: 6
  validation_shots: 5
  validate_every: 3000
  checkpoint_every: 500
  log_every: 10
