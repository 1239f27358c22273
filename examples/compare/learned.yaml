# The three learned policies (IGML-P, IGML-PN, GR-ConvNet) side by side on the whole of Test
# Sets 1 and 2 and the noise tasks, plus indiscriminate grasping of 100 lone novel objects:
# baselines.yaml without the template matcher, which takes seconds per image and so most of
# that file's time (use baselines.yaml --max-tasks N for all four).
#   fewgrasp dataset generate examples/datasets/default.yaml --out build-grconv/datasets/default
#   fewgrasp compare examples/compare/learned.yaml
# Paths are relative to this file.
name: learned
dataset: ../../build-grconv/datasets/default
output: ../../build-grconv/compare/learned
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
