# Indiscriminate grasping (paper §IV-D) with the shipped GR-ConvNet: the same 200 scenes as
# indiscriminate.yaml (20 objects from the 12 single-object families, each alone at 10 random
# poses; same scene seed, pipeline seed and families), the best quality peak after Gaussian
# filtering grasped once per trial, success = lifted and dropped into the bin. Issue 5's target
# for GR-ConvNet on single-object scenes: at least 90 %.
#   build/bin/fewgrasp run examples/pipelines/indiscriminate_grconvnet.yaml
# Success rate = the "Episodes: N/200 succeeded" line of out/indiscriminate_grconvnet/report.md.
# Relative paths are resolved against this file's folder.
name: indiscriminate_grconvnet
seed: 3
output: ../../out/indiscriminate_grconvnet
episodes: 200
scene:
  plugin: experiment_scenes
  params:
    scenario: single            # hammer, shuttlecock, bottle, mug, light_bulb, toy_animal, ... (cycled)
    episodes: 200
    objects: 20                 # 20 distinct objects x 10 poses
    distractors: 0
    support: 0                  # nothing is demonstrated
policy:
  plugin: grconvnet
  params:
    checkpoint: ../../plugins/policy/grconvnet/models/grconvnet.pt
    threads: 2
decoder:
  plugin: quality_peaks         # Gaussian filtering, one peak (Kumra et al.'s post-processing)
  params: {max_grasps: 8}
planner:
  plugin: ompl_ur5
  params: {planner: RRTConnect}
executor:
  plugin: pick
  params:
    adapt: false                # GR-ConvNet learns nothing from demonstrations
    threshold: 0.0              # always try the best grasp
    targets: any
    place: bin
    max_attempts: 1             # one trial per pose
    frames: 1
