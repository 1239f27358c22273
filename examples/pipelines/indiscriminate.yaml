# Indiscriminate grasping (paper §IV-D): the unadapted IGML meta-policy (no support, no fast
# adaptation: issue 5 item 3) through the single decoder, one object alone on the table at a random
# pose, one grasp per trial, success = lifted and dropped into the bin. 200 trials.
# Paper (real UR5, 20 objects x 10 random poses): 185/200 = 92.5 %.
# As in the paper: 20 fixed objects (from the 12 single-object families, cycled), each shown
# alone at 10 random poses (objects: 20, episode i shows object i % 20).
#   build/bin/fewgrasp run examples/pipelines/indiscriminate.yaml
# Success rate = the "Episodes: N/200 succeeded" line of out/indiscriminate/report.md; failure
# causes (grasp_slipped, grasp_damaged, ...) are totalled there and listed in results.csv.
# Relative paths are resolved against this file's folder.
name: indiscriminate
seed: 3
output: ../../out/indiscriminate
episodes: 200
scene:
  plugin: experiment_scenes
  params:
    scenario: single            # hammer, shuttlecock, bottle, mug, light_bulb, toy_animal, ... (cycled)
    episodes: 200
    objects: 20                 # 20 distinct objects x 10 poses
    distractors: 0
    support: 0                  # nothing is demonstrated
policy:
  plugin: igml_p
  params:
    checkpoint: ../../plugins/policy/igml/models/igml_p.pt
    threads: 2
decoder:
  plugin: single                # argmax of branch o1 of the meta-policy's maps
  params:
    branch_separation_cells: 0  # unadapted, the branches name no objects: o2 must not push o1 away
    candidates: 8               # tested for feasibility before the one trial
planner:
  plugin: ompl_ur5
  params: {planner: RRTConnect}
executor:
  plugin: pick
  params:
    adapt: false                # the meta-policy as trained
    threshold: 0.0              # always try the best grasp
    targets: any
    place: bin
    max_attempts: 1             # one trial per pose (an executed grasp; refused candidates are not trials)
    frames: 1
