# The smallest world the Python binding tests need: one test task with two support images and
# two queries (generated once per pytest session into a temporary folder).
format_version: 1
name: python_bindings
seed: 11
catalogue: {train_objects: 4, test_objects: 6}
splits:
  test1: {pool: test, tasks: 1, clutter: [C], support: 2, query: 2}
