# Heavy clutter cleared 10 times (paper §IV-D): 20 objects in dense clutter, nothing demonstrated;
# the unadapted IGML meta-policy grasps whatever it is most confident about and drops it into the
# bin beside the table, until the table is clear, grasps keep failing or 60 tries are spent.
# Paper (real UR5): 23.5 attempts on average to clear 20 objects, grasp success 85.1 %.
#   build/bin/fewgrasp run examples/pipelines/clutter.yaml
# Grasp success = true_picks / attempts, attempts per object = attempts / targets, both from the
# metric totals of out/clutter/report.md (targets = objects the arrangement really placed: dense
# arrangements may fit fewer than 20). Failure causes are the grasp_* and plan_* totals.
# Relative paths are resolved against this file's folder.
name: clutter
seed: 4
output: ../../out/clutter
episodes: 10
scene:
  plugin: experiment_scenes
  params:
    scenario: clutter
    episodes: 10
    distractors: 20             # the 20 objects of the heap
    clutter: D
policy:
  plugin: igml_p
  params:
    checkpoint: ../../plugins/policy/igml/models/igml_p.pt
    threads: 2
decoder:
  plugin: single
  params:
    max_instances: 10           # alternatives after a failed spot
    branch_separation_cells: 0  # unadapted, the branches name no objects: o2 must not push o1 away
planner:
  plugin: ompl_ur5
  params: {planner: RRTConnect}
executor:
  plugin: pick
  params:
    adapt: false
    threshold: 0.0
    targets: any
    place: bin
    max_attempts: 60            # executed grasps plus grasps the planner refused
    max_failures: 8
    frames: 8
