# Insertion (paper §IV-F, insertion task, after Berscheid et al.): a peg and a block with a hole
# it fits, three distractors, 20 single-hole insertions. IGML-P adapts with 20 gradient steps (as
# the paper) on five demonstrations: branch o1 the peg's grasping point p1, branch o2 its tip p2;
# the two_point decoder gives p1, p2 and the peg's orientation; the insertion executor finds the
# hole in the depth image, grasps the peg, turns it tip down and pushes it in.
# Success = tip within 2 mm of the hole's centre, axis within 5 degrees of vertical, peg fits.
# Paper (real UR5, 20 insertions): 80 %.
#   build/bin/fewgrasp run examples/pipelines/insertion.yaml
# Success = "Episodes: N/20 succeeded" in out/insertion/report.md; inserted / offset / tilted /
# jammed, position_error_mm and tilt_deg are in results.csv.
# Relative paths are resolved against this file's folder.
name: insertion
seed: 7
output: ../../out/insertion
episodes: 20
scene:
  plugin: experiment_scenes
  params:
    scenario: insertion
    episodes: 20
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
