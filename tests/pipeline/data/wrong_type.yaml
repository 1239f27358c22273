name: discs
scene:
  plugin: test_discs
  params:
    episodes: three
policy:
  plugin: test_colour
decoder:
  plugin: test_argmax
executor:
  plugin: test_locate
  params:
    tolerance_px: [1, 2]
