name: discs
scene:
  plugin: test_discs
policy:
  plugin: igml_q
decoder:
  plugin: test_argmax
