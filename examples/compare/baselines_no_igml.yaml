# The two baselines alone (no IGML checkpoint needed), on the same sets as baselines.yaml.
#   fewgrasp compare examples/compare/baselines_no_igml.yaml
name: baselines_no_igml
dataset: ../../build-grconv/datasets/default
output: ../../build-grconv/compare/baselines_no_igml
seed: 1
splits: [test1, test2, noise]
shots: [1, 5]
figures: true
single_object_scenes: 100
single_object_pool: test
policies:
  - label: GR-ConvNet
    plugin: grconvnet
    params: { checkpoint: ../../plugins/policy/grconvnet/models/grconvnet.pt }
    decoder: { plugin: quality_peaks, params: { max_grasps: 2 } }
  - label: Template matching
    plugin: template_match
    decoder: { plugin: quality_peaks, params: { max_grasps: 1, min_distance: 10 } }
    indiscriminate: false
