# upright_100.yaml with the head's end taken from the decoder's p2, as before issue 24's head-end cues
# (docs/executors.md, "Head end"): the baseline they are measured against.
#   nice -n 5 build/bin/fewgrasp run examples/pipelines/upright_100_decoder_end.yaml
# Relative paths are resolved against this file's folder.
name: upright_100_decoder_end
seed: 6
output: ../../out/upright_100_decoder_end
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
    head_by_width: false
    head_by_rim_band: false
