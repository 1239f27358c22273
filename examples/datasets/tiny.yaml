# A tiny world for tests and quick looks: 4 train tasks, 3 test tasks per test split, 1 noise task.
#   fewgrasp dataset generate examples/datasets/tiny.yaml --out /tmp/tiny
format_version: 1
name: tiny
seed: 7
catalogue:
  train_objects: 16
  test_objects: 14
  assembly_objects: 4
  unseen_validation_objects: 4
  unseen_test_objects: 12
splits:
  train:
    pool: train
    tasks: 4
    clutter: [N, C, D]
    support: 2
    query: 2
    training: 4
  test1:
    pool: test
    tasks: 3
    clutter: [N, C, D]
    support: 2
    query: 2
  test2:
    pool: test
    tasks: 3
    clutter: [N, C, D]
    support: 2
    query: 2
    query_distractors: from_support
  noise:
    pool: test
    tasks: 1
    clutter: [D]
    support: 2
    query: 2
    noise: true
  val_unseen:
    pool: unseen_validation
    tasks: 1
    clutter: [C]
    support: 2
    query: 2
  test1_unseen:
    pool: unseen_test
    tasks: 2
    clutter: [N, D]
    support: 2
    query: 2
