# Issue 23 variant (docs/RESULTS.md, "Issue 23"): the shipped pipeline with one change: the decoder applies
# the calibration fitted for the shipped IGML-P (plugins/policy/igml/models/igml_p.calibration.yaml), so that the
# threshold 0.8 is a calibrated confidence.
# Pick and place 2 (paper §IV-C, second scenario): objects picked in a predefined order and put
# into a box, threshold 0.8, 10 runs. Paper (real UR5): precision 93.4 %, recall 87.1 % (reported
# for both scenarios together).
# Every episode is one cluttered scene holding one object of each of `families` and a box;
# the executor asks for them in that order, adapting the policy to each target's own five
# demonstrations in turn; lifting an object out of its turn is a false pick.
#   build/bin/fewgrasp run examples/pipelines/pick_place_2.yaml
# Precision and recall: out/pick_place_2/precision_recall.csv; details in results.csv, report.md.
# Relative paths are resolved against this file's folder.
name: pick_place_2
seed: 2
output: ../../out/pick_place_2_calibrated
episodes: 100
scene:
  plugin: experiment_scenes
  params:
    scenario: pick_place
    episodes: 100
    ordered: true
    families: [mug, light_bulb, ball, peg, fruit]   # the predefined order
    distractors: 4
    support: 5
policy:
  plugin: igml_p
  params:
    checkpoint: ../../plugins/policy/igml/models/igml_p.pt
    threads: 2
decoder:
  plugin: single
  params: {max_instances: 5, candidates: 8, calibration: ../../plugins/policy/igml/models/igml_p.calibration.yaml}
planner:
  plugin: ompl_ur5
  params: {planner: RRTConnect}
executor:
  plugin: pick
  params:
    shots: 5
    threshold: 0.8
    targets: instance           # only the object whose turn it is
    place: container
    max_attempts: 4             # per target
    max_failures: 3
    frames: 4
