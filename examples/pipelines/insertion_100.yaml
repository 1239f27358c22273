# insertion.yaml at 100 episodes (issue 24): the same scenes' generator, seed and settings, five
# times as many episodes, so that the success rate's Wilson 95 % interval is about +-5 points
# instead of +-15. The report's headline "insertion success" gives the rate with its interval, and
# figures/insertion_errors.png the histograms of the pose errors (decoded and refined in depth)
# against the world's truth, the hole, in-hand and contact errors.
# Paper (real UR5, 20 tests): 80 %.
#   nice -n 10 build/bin/fewgrasp run examples/pipelines/insertion_100.yaml
# Relative paths are resolved against this file's folder.
name: insertion_100
seed: 7
output: ../../out/insertion_100
episodes: 100
scene:
  plugin: experiment_scenes
  params:
    scenario: insertion
    episodes: 100
    distractors: 3
    support: 5
policy:
  plugin: igml_p
  params:
    checkpoint: ../../plugins/policy/igml/models/igml_p.pt
    inner_steps: 20             # the paper's 20 adaptation steps for insertion
    threads: 2
decoder:
  plugin: two_point
  # p2 on the same object as p1 (the raised surface p1 lies on in depth, and near it): the tip lies at most about 5 cm from where the peg is held
  params: {point_branch: 0, second_branch: 1, closing: maps, second_point_within_m: 0.07,
           second_point_on_object: true}
planner:
  plugin: ompl_ur5
  params: {planner: RRTConnect}
executor:
  plugin: insertion
  params:
    shots: 5
    threshold: 0.0
    position_tolerance_m: 0.002
    angle_tolerance_deg: 5
    frames: 2
