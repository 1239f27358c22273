# The default world for evaluation only: every split of examples/datasets/default.yaml with
# the same seeds, but train, test2, noise and test2_unseen cut to one task (train to 5
# training examples). A split's scenes do not depend on the other splits' task counts, so its
# test1, val_unseen and test1_unseen are those of the default dataset, task for task, in
# about a tenth of the generation time (964 examples).
#   fewgrasp dataset generate examples/datasets/default_eval.yaml --out build-igml/datasets/default_eval
format_version: 1
name: default_eval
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
  families: []          # empty = all 14 seen families (see docs/world.md)
  # Beside the seen families: procedural part assemblies whose designated part is drawn at
  # random (training only), and held-out families that no training task uses, with the
  # validation families apart from the test families.
  assembly_objects: 60
  unseen_validation_objects: 16   # 4 families x 4
  unseen_test_objects: 48         # 12 families x 4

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
  # 150 tasks x 41 examples: 39 for meta-training, 2 held out (the paper's "Trained" column).
  # Targets and distractors come from the seen families' train objects and the assemblies;
  # half of the examples are rendered with the noise options (lighting, shadows, depth).
  train:
    pool: train
    tasks: 1
    clutter: [N, C, D]
    support: 5            # the first 5 training examples serve as demonstrations
    query: 2              # held-out examples
    training: 5
    look_variation: 0.5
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
    tasks: 1
    clutter: [N, C, D]
    support: 5
    query: 6
    query_distractors: from_support
  # 3 tasks with shadows, depth noise and holes, lighting and background changes.
  noise:
    pool: test
    tasks: 1
    clutter: [N, C, D]
    support: 5
    query: 6
    noise: true
  # Held-out families. Choose models and settings on val_unseen (its own 4 families), never
  # on the two unseen test sets (12 other families, Test Sets 1 and 2 layout).
  val_unseen:
    pool: unseen_validation
    tasks: 24
    clutter: [N, C, D]
    support: 5
    query: 6
  test1_unseen:
    pool: unseen_test
    tasks: 30
    clutter: [N, C, D]
    support: 5
    query: 6
    query_distractors: any
  test2_unseen:
    pool: unseen_test
    tasks: 1
    clutter: [N, C, D]
    support: 5
    query: 6
    query_distractors: from_support

output:
  png_compression: 1
