# The README's main job: pick and place on the built-in demo scene (paper §IV-C, first scenario).
# Each episode shows the robot five rendered demonstrations of a kind of target (two identical
# copies on the table among six distractors) and of its box; the shipped IGML-P adapts on them
# (one inner step), then the pick executor looks, takes the most confident o1 grasp at or above
# the threshold, plans it for the UR5, grasps with the physical outcome model, puts what it
# lifted into the box that branch o2 found (its first peak at or above the executor's
# container_threshold whose depth shows a box's inside), and looks again.
# Paper (real UR5, 10 runs): precision 93.4 %, recall 87.1 % at threshold 0.8 (see the note at
# the threshold below). This demo runs five episodes (one per target kind), well under a minute
# on 2 cores; the full experiment is examples/pipelines/pick_place_1.yaml.
#   build/bin/fewgrasp run examples/pick_and_place/demo.yaml       (or scripts/demo.sh)
# Prints precision and recall after each episode and the frames written; the report is
# out/demo/report.md (+ results.csv, precision_recall.csv, figures/*.png).
# Relative paths are resolved against this file's folder.
name: demo_pick_and_place
seed: 1
output: ../../out/demo
episodes: 5
scene:
  plugin: experiment_scenes
  params:
    scenario: pick_place        # fruit, ball, light_bulb, peg, mug in turn, each with its box
    episodes: 5
    copies: 2
    distractors: 6
    support: 5
policy:
  plugin: igml_p
  params:
    checkpoint: ../../plugins/policy/igml/models/igml_p.pt
    threads: 2
decoder:
  plugin: single
  params:
    max_instances: 5            # confidence peaks per branch, so a failed spot has alternatives
planner:
  plugin: ompl_ur5
  params: {planner: RRTConnect}
executor:
  plugin: pick
  params:
    shots: 5
    # The paper picks at confidence >= 0.8. The compact IGML-P shipped here (trained in under
    # 2 h on 2 cores) is rarely that confident, so at 0.8 it skips nearly every grasp
    # (measured: pick_place_1.yaml lifts nothing). The demo uses 0.3 to show the whole loop;
    # examples/pipelines/pick_place_1.yaml keeps the paper's 0.8. See docs/RESULTS.md.
    threshold: 0.3
    targets: family             # any copy of the demonstrated kind counts
    place: container            # into the box found by branch o2
    max_attempts: 6
    max_failures: 3
    frames: 4
