# Pick and place 2 (paper §IV-C, second scenario): objects picked in a predefined order and put
# into a box, threshold 0.8, 10 runs. Paper (real UR5): precision 93.4 %, recall 87.1 % (reported
# for both scenarios together).
# APPROXIMATION: neither the experiment_scenes scene nor the pick executor has a notion of an
# order of several different targets in one scene (one (o1, o2) task per episode, each episode a
# fresh scene). Here the order is the order of `families`: episode i asks for the single object of
# families[i % 5] and its box, in that order, each in its own cluttered scene.
#   build/bin/fewgrasp run examples/pipelines/pick_place_2.yaml
# Precision and recall: out/pick_place_2/precision_recall.csv; details in results.csv, report.md.
# Relative paths are resolved against this file's folder.
name: pick_place_2
seed: 2
output: ../../out/pick_place_2
episodes: 10
scene:
  plugin: experiment_scenes
  params:
    scenario: pick_place
    episodes: 10
    families: [mug, light_bulb, ball, peg, fruit]   # the predefined order, cycled twice
    copies: 1
    distractors: 8
    support: 5
policy:
  plugin: igml_p
  params:
    checkpoint: ../../plugins/policy/igml/models/igml_p.pt
    threads: 2
decoder:
  plugin: single
  params: {max_instances: 5}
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
    max_attempts: 4
    max_failures: 3
    frames: 4
