name: discs
seed: 3
output: out/discs
scene:
  plugin: test_discs
  params: {episodes: 4, size: 128, size: 4096}
policy:
  plugin: test_colour
decoder:
  plugin: test_argmax
executor:
  plugin: test_locate
executor:
  plugin: no_such_executor
