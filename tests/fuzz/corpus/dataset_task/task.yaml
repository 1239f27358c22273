format_version: 1
id: task_000
split: train
targets:
  - {branch: 0, object: hammer_000, point: 0}
  - {branch: 1, object: screwdriver_001, point: 0}
clutter: N
noise: false
support_distractors: [fruit_001, peg_000, screwdriver_000, shuttlecock_000]
examples:
  support: [e000, e001]
  query: [h00, h01]
  training: [e000, e001, e002, e003]
  held_out: [h00, h01]
