name: discs
scene:
  plugin: test_discs
policy:
  plugin: test_colour
  params:
    sharpnes: 0.1
decoder:
  plugin: test_argmax
executor:
  plugin: test_locate
extra_section: 1
