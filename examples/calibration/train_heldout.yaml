# Held-out images of the TRAINING objects for fitting a policy's confidence calibration
# (`fewgrasp calibrate`, docs/executors.md): the shipped models' train pool (catalogue and seed of
# examples/datasets/default.yaml), 45 tasks with 5 demonstrations and 6 held-out examples each,
# and no meta-training images. No test object appears; a calibration must never see a test split.
#   build/bin/fewgrasp dataset generate examples/calibration/train_heldout.yaml --out /work/data/train_heldout
#   build/bin/fewgrasp calibrate --dataset /work/data/train_heldout --policy igml_p \
#       --checkpoint plugins/policy/igml/models/igml_p.pt --decoder single --output out/calibration
format_version: 1
name: train_heldout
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
  train:
    pool: train
    tasks: 45
    clutter: [N, C, D]
    support: 5
    query: 6              # held-out examples: never trained on
    training: 0
