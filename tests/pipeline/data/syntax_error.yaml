name: discs
scene: {plugin: test_discs
policy:
