# IGML-P, IGML-PN, GR-ConvNet and the template-matching baseline on Test Sets 1 and 2 and the
# noise tasks of the default dataset, side by side (Table I layout), plus a Table II-like
# summary and indiscriminate grasping of 100 lone novel objects.
#   fewgrasp dataset generate examples/datasets/default.yaml --out build-grconv/datasets/default
#   fewgrasp compare examples/compare/baselines.yaml
# Paths are relative to this file. The IGML checkpoints come from `fewgrasp train` with the
# configs in examples/training/ (see docs/RESULTS.md for which ones were trained).
name: baselines
dataset: ../../build-grconv/datasets/default
output: ../../build-grconv/compare/baselines
seed: 1
splits: [test1, test2, noise]
shots: [1, 5]
figures: true
single_object_scenes: 100
single_object_pool: test
policies:
  - label: IGML-P
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt }
    decoder: { plugin: single }
  - label: IGML-PN
    plugin: igml_pn
    params: { checkpoint: ../../plugins/policy/igml/models/igml_pn.pt }
    decoder: { plugin: single }
  - label: GR-ConvNet
    plugin: grconvnet
    params: { checkpoint: ../../plugins/policy/grconvnet/models/grconvnet.pt }
    decoder: { plugin: quality_peaks, params: { max_grasps: 2 } }
  - label: Template matching
    plugin: template_match
    decoder: { plugin: quality_peaks, params: { max_grasps: 1, min_distance: 10 } }
    indiscriminate: false
