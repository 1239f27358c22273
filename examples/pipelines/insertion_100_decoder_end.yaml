# insertion_100.yaml with the tip's end taken from the decoder's p2, as before issue 24's head-end cues
# (docs/executors.md, "Head end"): the baseline they are measured against.
#   nice -n 5 build/bin/fewgrasp run examples/pipelines/insertion_100_decoder_end.yaml
# Relative paths are resolved against this file's folder.
name: insertion_100_decoder_end
seed: 7
output: ../../out/insertion_100_decoder_end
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
    tip_by_width: false
