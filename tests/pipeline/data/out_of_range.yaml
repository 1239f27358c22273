name: discs
scene:
  plugin: test_discs
  params:
    size: 4096
policy:
  plugin: test_colour
decoder:
  plugin: test_argmax
executor:
  plugin: test_locate
