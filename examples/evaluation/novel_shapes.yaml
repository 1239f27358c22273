# The shipped IGML-P on novel shapes with the test-time settings chosen on val_unseen
# (docs/RESULTS.md, "Issue 22, continued"): five inner steps instead of the one it was
# meta-trained with (its learned step sizes unchanged) and point-level part contrast 30, beside
# its defaults; on the seen families' Test Set 1 and the two unseen-family test sets.
# These settings were chosen on val_unseen alone; the test sets were run once, afterwards.
#   fewgrasp dataset generate examples/datasets/default.yaml --out build-igml/datasets/default
#   fewgrasp eval examples/evaluation/novel_shapes.yaml
# Paths are relative to this file.
evaluation:
  dataset: ../../build-igml/datasets/default
  output: ../../build-igml/eval/novel_shapes
  shots: [1, 5]
  splits: [test1, test1_unseen, test2_unseen]
policies:
  - name: IGML-P
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt }
  - name: IGML-P inner 5 contrast 30
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt, inner_steps: 5, part_contrast: 30 }
decoder:
  plugin: single
