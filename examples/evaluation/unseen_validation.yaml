# Settings for novel shapes chosen on the unseen-family validation split (val_unseen: the four
# held-out validation families), never on the unseen test sets: the shipped IGML-P with the
# object-level appearance matching alone, with point-level part contrast at two strengths, with
# five inner steps at test time plus contrast 30 (docs/RESULTS.md, "Issue 22, continued").
#   fewgrasp dataset generate examples/datasets/default.yaml --out build-igml/datasets/default
#   fewgrasp eval examples/evaluation/unseen_validation.yaml
# Paths are relative to this file.
evaluation:
  dataset: ../../build-igml/datasets/default
  output: ../../build-igml/eval/unseen_validation
  shots: [1, 5]
  splits: [val_unseen]
policies:
  - name: IGML-P
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt }
  - name: IGML-P contrast 10
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt, part_contrast: 10 }
  - name: IGML-P contrast 30
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt, part_contrast: 30 }
  - name: IGML-P inner 5 contrast 30
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt, inner_steps: 5, part_contrast: 30 }
  - name: IGML-P gamma 8
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt, appearance_gamma: 8 }
decoder:
  plugin: single
