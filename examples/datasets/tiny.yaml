# A tiny world for tests and quick looks: 4 train tasks, 3 test tasks per test split, 1 noise task.
#   fewgrasp dataset generate examples/datasets/tiny.yaml --out /tmp/tiny
format_version: 1
name: tiny
seed: 7
catalogue:
  train_objects: 16
  test_objects: 14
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
