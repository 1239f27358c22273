# Complex shapes, IGML-P (paper §IV-E, Table III): hammer, shuttlecock (badminton), toy airplane
# and bottle, one object alone at a random pose, 25 trials each (the paper: 20); the shipped IGML-P adapts on five
# demonstrations of the designated grasping point, then one grasp per trial, success = lifted
# (no slip, no damage) and dropped into the bin.
# Paper (real UR5), successes of 20: hammer 20, badminton 20, airplane 20, bottle 16.
# Compare: complex_grconvnet.yaml (the same 100 scenes), paired: fewgrasp paired out/complex_igml_p/results.csv out/complex_grconvnet/results.csv
#   build/bin/fewgrasp run examples/pipelines/complex_igml_p.yaml
# Per object: grep -c '_hammer,1,' out/complex_igml_p/results.csv   (also _shuttlecock, _toy_airplane, _bottle)
# Relative paths are resolved against this file's folder.
name: complex_igml_p
seed: 5
output: ../../out/complex_igml_p
episodes: 100
scene:
  plugin: experiment_scenes
  params:
    scenario: single
    episodes: 100
    families: [hammer, shuttlecock, toy_airplane, bottle]   # cycled: 25 episodes each
    distractors: 0
    support: 5
policy:
  plugin: igml_p
  params:
    checkpoint: ../../plugins/policy/igml/models/igml_p.pt
    threads: 2
decoder:
  plugin: single
  params: {candidates: 8}      # tested for feasibility before the one trial
planner:
  plugin: ompl_ur5
  params: {planner: RRTConnect}
executor:
  plugin: pick
  params:
    shots: 5
    threshold: 0.0              # one trial: take the best grasp
    targets: instance
    place: bin
    max_attempts: 1
    frames: 1
