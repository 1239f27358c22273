format_version: 1
id: q00
clutter: C
noise: false
objects:
  - id: spatula_001
    family: spatula
    instance: 1
    branch: 0
    visible_fraction: 1.000
    grasps:
      - {point: 0, part: handle, x: 224.75, y: 302.41, angle: 61.49, width: 35.20}
    target_grasps:
      - {point: 0, part: handle, x: 224.75, y: 302.41, angle: 61.49, width: 35.20}
  - id: shuttlecock_001
    family: shuttlecock
    instance: 2
    branch: 1
    visible_fraction: 1.000
    grasps:
      - {point: 0, part: cork, x: 384.19, y: 213.36, angle: 88.36, width: 47.24}
    target_grasps:
      - {point: 0, part: cork, x: 384.19, y: 213.36, angle: 88.36, width: 47.24}
  - id: hole_block_001
    family: hole_block
    instance: 3
    branch: -1
    visible_fraction: 1.000
    grasps:
      - {point: 0, part: side_left, x: 108.31, y: 134.79, angle: 22.51, width: 87.37, p2: [106.01, 117.89]}
  - id: toy_animal_001
    family: toy_animal
    instance: 4
    branch: -1
    visible_fraction: 1.000
    grasps:
      - {point: 0, part: tail, x: 107.34, y: 220.41, angle: 110.81, width: 28.75}
      - {point: 1, part: body, x: 161.49, y: 196.32, angle: 110.81, width: 82.90}
