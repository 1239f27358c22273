# Issue 23 variant (docs/RESULTS.md, "Issue 23"): the shipped pipeline with one change, named below.
# Pick and place 1 (paper §IV-C, first scenario): five kinds of targets (fruit, ball, light bulb,
# peg, mug), three identical copies of the kind on the table among six distractors, picked out of
# the clutter with the shipped IGML-P (5-shot, one inner step) and put into their box (o2),
# confidence threshold 0.8, 100 runs (20 per kind; the paper: 10).
# Paper (real UR5): precision 93.4 %, recall 87.1 %.
#   build/bin/fewgrasp run examples/pipelines/pick_place_1.yaml
# Precision and recall over all runs: out/pick_place_1/precision_recall.csv (also logged after
# each episode); per-episode counts in results.csv, pictures in figures/, summary in report.md.
# Relative paths are resolved against this file's folder.
name: pick_place_1
seed: 1
output: ../../out/pick_place_1_calibrated
episodes: 100
scene:
  plugin: experiment_scenes
  params:
    scenario: pick_place        # default families: fruit, ball, light_bulb, peg, mug (cycled)
    episodes: 100
    copies: 3
    distractors: 6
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
    targets: family             # any of the copies of the demonstrated kind
    place: container
    max_attempts: 8
    max_failures: 3
    frames: 6
