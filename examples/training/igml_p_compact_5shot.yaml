# Second stage of the shipped IGML-P: igml_p_compact.yaml's final.pt meta-trained 30 000 steps
# more with five support images per task (as at 5-shot test), and the weights of every 100th
# step from step 10 000 on averaged into final.pt (stochastic weight averaging; docs/igml.md).
#   fewgrasp train examples/training/igml_p_compact.yaml --threads 1         # stage 1
#   fewgrasp train examples/training/igml_p_compact_5shot.yaml --threads 1   # stage 2: 58 min 33 s alone (2026-12-17, 117 ms a step)
# The shipped igml_p.pt's stage 1 is the one of models/README.md (40 000 of its steps on the
# labels before the symmetric-label fix); a fresh stage 1 at this commit differs.
# Paths are relative to this file.
seed: 1
output: ../../build-igml/train/igml_p_compact_5shot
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
  init_checkpoint: ../../build-igml/train/igml_p_compact/final.pt
  steps: 30000
  average_from: 10000      # every 100th step's weights from here on go into final.pt's mean (201 snapshots)
  average_every: 100
  support_shots: 5         # stage 1 adapts on one image; the policy is used 5-shot
  query_per_task: 4
  tasks_per_step: 1
  meta_lr: 0.0003          # between stage 1's 1e-3 and 1e-4: the averaged weights should differ
  second_order: true
  learn_inner_lr: true
  meta_kappa: 1.0
  meta_alpha: 9.0
  meta_nu: 9.0
  grad_clip: 10.0
  validation_tasks: 6
  validation_shots: 5
  validate_every: 5000
  checkpoint_every: 500
  log_every: 10
