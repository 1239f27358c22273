# upright.yaml at 100 episodes (issue 24): the same scenes' generator, seed and settings, five
# times as many episodes, so that the success rate's Wilson 95 % interval is about +-5 points
# instead of +-15. The report's headline "upright success" gives the rate with its interval, and
# figures/upright_errors.png the histograms of the pose errors (decoded and refined in depth)
# against the world's truth.
# Paper (real UR5, 20 tests): 95 %.
#   nice -n 10 build/bin/fewgrasp run examples/pipelines/upright_100.yaml
# Relative paths are resolved against this file's folder.
name: upright_100
seed: 6
output: ../../out/upright_100
episodes: 100
scene:
  plugin: experiment_scenes
  params:
    scenario: upright           # default families: bottle, bottle, bottle, mug
    episodes: 100
    distractors: 2
    support: 5
policy:
  plugin: igml_p
  params:
    checkpoint: ../../plugins/policy/igml/models/igml_p.pt
    threads: 2
decoder:
  plugin: two_point
  # p2 on the same object as p1 (the raised surface p1 lies on in depth, and near it): the head lies at most about 16 cm from the middle of the body
  params: {point_branch: 0, second_branch: 1, closing: maps, second_point_within_m: 0.18,
           second_point_on_object: true}
planner:
  plugin: ompl_ur5
  params: {planner: RRTConnect}
executor:
  plugin: upright_place
  params:
    shots: 5
    threshold: 0.0
    tolerance_deg: 15
    frames: 2
