# Pick and place 1 (paper §IV-C) with the torch-free template-matching baseline policy:
# five kinds of targets, two identical copies each, into their box (o2), threshold 0.8.
name: pick_place_template
seed: 11
output: ../../out/pick_place_template
episodes: 3
scene:
  plugin: experiment_scenes
  params: {scenario: pick_place, episodes: 10, copies: 2, distractors: 6}
policy:
  plugin: template_match
decoder:
  plugin: quality_peaks
  params: {max_grasps: 5}
executor:
  plugin: pick
  params: {threshold: 0.5, place: container, targets: instance, max_attempts: 6, frames: 4}
