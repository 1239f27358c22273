# Stage 1 of the shipped GR-ConvNet checkpoint (models/grconvnet.pt); stage 2 is
# finetune_grconvnet_good.yaml, which starts from this run's final.pt.
#   fewgrasp dataset generate examples/datasets/default.yaml --out build-grconv/datasets/default
#   fewgrasp train plugins/policy/grconvnet/train_grconvnet.yaml --threads 2
# Paths are relative to this file. Labels: every designated grasp of every object in each
# training image (indiscriminate), drawn as GR-ConvNet's middle-third rectangles.
seed: 1
output: ../../../build-grconv/train/grconvnet
policy:
  plugin: grconvnet
  params:
    channels: 32          # GR-ConvNet3, 1,900,900 parameters
    input_size: 224
    width_scale_px: 150
    dropout: 0.1
training:
  dataset: ../../../build-grconv/datasets/default
  split: train
  steps: 1700             # a fixed step count keeps training deterministic (a time limit would not);
                          # ~7 s per batch of 8 here with 2 threads (see docs/RESULTS.md)
  batch_size: 8
  learning_rate: 0.001
  learning_rate_milestones: [1400]   # then 1e-4 for the last 300 steps, to settle on a minimum
  learning_rate_gamma: 0.1
  checkpoint_every: 25
  validate_every: 100
  validation_examples: 30
  augment: true
  labels: designated      # the designated points only (the good grasps came later: stage 2)
