# upright_100.yaml with the depth refinement off (issue 24's "before"):
# the decoded grasp as it is, no other grasp along the body when the planner refuses.
#   nice -n 10 build/bin/fewgrasp run examples/pipelines/upright_100_unrefined.yaml
# Relative paths are resolved against this file's folder.
name: upright_100_unrefined
seed: 6
output: ../../out/upright_100_unrefined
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
    refine_pose: false
