# Complex shapes, GR-ConvNet (paper §IV-E, Table III): the same 100 scenes as complex_igml_p.yaml
# (hammer, shuttlecock, toy airplane, bottle x 25, one object at a random pose) with the shipped
# GR-ConvNet, an indiscriminate grasp detector: no demonstration, the best quality peak is grasped.
# Paper (real UR5), successes of 20: hammer 10, badminton 6, airplane 16, bottle 1.
#   build/bin/fewgrasp run examples/pipelines/complex_grconvnet.yaml
# Per object: grep -c '_hammer,1,' out/complex_grconvnet/results.csv   (also _shuttlecock, _toy_airplane, _bottle)
# The scenes are those of complex_igml_p.yaml: same scene seed, pipeline seed and families; the
# support images (not rendered here, support: 0) come from separate random streams.
# Relative paths are resolved against this file's folder.
name: complex_grconvnet
seed: 5
output: ../../out/complex_grconvnet
episodes: 100
scene:
  plugin: experiment_scenes
  params:
    scenario: single
    episodes: 100
    families: [hammer, shuttlecock, toy_airplane, bottle]
    distractors: 0
    support: 0
policy:
  plugin: grconvnet
  params:
    checkpoint: ../../plugins/policy/grconvnet/models/grconvnet.pt
    threads: 2
decoder:
  plugin: quality_peaks         # Gaussian filtering, one peak (Kumra et al.'s post-processing)
  params: {max_grasps: 8}      # candidates, tested for feasibility before the one trial (as IGML-P)
planner:
  plugin: ompl_ur5
  params: {planner: RRTConnect}
executor:
  plugin: pick
  params:
    adapt: false                # GR-ConvNet learns nothing from demonstrations
    threshold: 0.0
    targets: instance
    place: bin
    max_attempts: 1
    frames: 1
