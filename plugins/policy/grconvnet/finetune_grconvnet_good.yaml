# Stage 2 of the shipped GR-ConvNet checkpoint (models/grconvnet.pt): the stage-1 model of
# train_grconvnet.yaml (designated points only) trained on, with every good grasp of every
# object as well (dataset good_grasps: each grasp the world's outcome model holds, docs/world.md).
#   fewgrasp train plugins/policy/grconvnet/train_grconvnet.yaml --threads 2         # stage 1
#   fewgrasp train plugins/policy/grconvnet/finetune_grconvnet_good.yaml --threads 2 # stage 2
# Paths are relative to this file.
seed: 1
output: ../../../build-grconv/train/grconvnet_good
policy:
  plugin: grconvnet
  params:
    checkpoint: ../../../build-grconv/train/grconvnet/final.pt   # stage 1's weights
    channels: 32
    input_size: 224
    width_scale_px: 150
    dropout: 0.1
training:
  dataset: ../../../build-grconv/datasets/default
  split: train
  steps: 400              # ~8 s per batch of 8 here with 2 threads
  batch_size: 8
  learning_rate: 0.001
  learning_rate_milestones: [300]   # then 1e-4, to settle
  learning_rate_gamma: 0.1
  checkpoint_every: 25
  validate_every: 50
  validation_examples: 30
  augment: true
  labels: good
