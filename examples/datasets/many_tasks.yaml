# default.yaml with four times as many meta-training tasks, each with fewer examples (360 x 11
# instead of 90 x 41, about as many images), for the experiment of docs/igml.md "Meta-training
# tasks": with 90 tasks a meta-learner meets each task some 500 times in 42 000 steps and might
# learn the tasks instead of learning to adapt. Measured 2026-12-17 (docs/RESULTS.md): no gain
# that one run per variant can show, so the shipped models train on default.yaml.
# The test splits are those of default.yaml, bit for bit: a split's stream does not depend on
# the number of tasks in the splits before it (docs/world.md, "Determinism").
#   fewgrasp dataset generate examples/datasets/many_tasks.yaml --out build-igml/datasets/many_tasks
# Format of the result: docs/dataset-format.md. World model: docs/world.md.
format_version: 1
name: many_tasks
seed: 1

# Top-down camera in the UR5 base frame (x forward, z up, table top at z = 0).
# It looks straight down; image top is far from the robot; 1 px ~ 0.88 mm on the table.
camera:
  width: 448
  height: 448
  fx: 680
  fy: 680
  cx: 224
  cy: 224
  position: [0.45, 0.0, 0.60]

# Object instances: 122 for training tasks, 47 novel ones for the test sets (disjoint).
catalogue:
  train_objects: 122
  test_objects: 47
  families: []          # empty = all 14 families (see docs/world.md)

# Arrangements. N: few objects well apart; C: object-rich, close; D: dense, distractors may
# rest on each other. Targets are never covered, keep free finger zones, and show at least
# min_target_visible of themselves.
scenes:
  distractors_n: [1, 3]
  distractors_c: [5, 8]
  distractors_d: [9, 13]
  gap_n_m: 0.03
  gap_c_m: 0.006
  target_clearance_m: 0.012
  margin_m: 0.012
  max_stack_m: 0.06
  attempts_per_object: 60
  min_target_visible: 0.9

# Environmental noise, used by splits with noise: true.
noise:
  shadows: true
  shadow_strength: 0.45
  depth_noise_m: 0.003
  depth_hole_fraction: 0.02
  lighting: 0.4
  background_change: true

splits:
  # 360 tasks x 11 examples: 9 for meta-training, 2 held out (the paper's "Trained" column).
  train:
    pool: train
    tasks: 360
    clutter: [N, C, D]
    support: 5            # the first 5 training examples serve as demonstrations
    query: 2              # held-out examples
    training: 9
  # Test Set 1: 30 tasks (10 N, 10 C, 10 D) x 6 queries = 180 images; distractors need not be in d_sup.
  test1:
    pool: test
    tasks: 30
    clutter: [N, C, D]
    support: 5
    query: 6
    query_distractors: any
  # Test Set 2: as Test Set 1, but every query distractor belongs to d_sup.
  test2:
    pool: test
    tasks: 30
    clutter: [N, C, D]
    support: 5
    query: 6
    query_distractors: from_support
  # 3 tasks with shadows, depth noise and holes, lighting and background changes.
  noise:
    pool: test
    tasks: 3
    clutter: [N, C, D]
    support: 5
    query: 6
    noise: true

output:
  png_compression: 1
