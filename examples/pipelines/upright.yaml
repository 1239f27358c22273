# Upright placement (paper §IV-F, bottle placement): three bottles and a mug (cycled: 15 bottle and
# 5 mug episodes) among two distractors, 20 tests. IGML-P adapts on five demonstrations whose
# branch o1 marks the grasping point p1 and branch o2 the head p2; the two_point decoder gives p1,
# p2 and the object's orientation in [0, 360); the upright_place executor grasps at p1, turns the
# object 90 degrees about the closing axis so that the perceived head goes up and stands it on a
# free spot. Success = standing head up within 15 degrees.
# Paper (real UR5, 20 tests): 95 %.
#   build/bin/fewgrasp run examples/pipelines/upright.yaml
# Success = "Episodes: N/20 succeeded" in out/upright/report.md; standing / upside_down / toppled
# and grasp failures are totalled there.
# Relative paths are resolved against this file's folder.
name: upright
seed: 6
output: ../../out/upright
episodes: 20
scene:
  plugin: experiment_scenes
  params:
    scenario: upright           # default families: bottle, bottle, bottle, mug
    episodes: 20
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
