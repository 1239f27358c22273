name: discs
seed: 3
output: out/discs
scene:
  plugin: test_discs
  params: {episodes: 4, size: 128}
policy:
  plugin: test_colour
decoder:
  plugin: test_argmax
executor:
  plugin: test_locate
  params:
    tolerance_px: 12
