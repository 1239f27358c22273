# A few minutes of IGML-P: checks that the loss falls and that the adapted policy beats the
# unadapted one before a real run (same settings as igml_p_compact.yaml, fewer steps).
seed: 7
output: ../../build-igml/train/igml_p_smoke
policy:
  plugin: igml_p
  params: { backbone: compact, compact_channels: [16, 32, 64, 64], head_channels: 64, inner_lr: 30.0 }
training:
  dataset: ../../build-igml/datasets/default
  steps: 300
  meta_lr: 0.001
  learn_inner_lr: true
  validation_tasks: 6
  validate_every: 100
  checkpoint_every: 50
  progress_seconds: 30
