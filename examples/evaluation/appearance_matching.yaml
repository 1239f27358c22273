# Table I with and without appearance matching, side by side, for the shipped IGML-P: the
# policies' default (appearance_gamma 32: each branch's maps weighted by how closely a cell's
# backbone features match the support's target cells) against the paper's maps (0). The
# weights are the same file; docs/igml.md says how the matching works, docs/RESULTS.md
# ("Appearance matching") what it gave.
#   fewgrasp dataset generate examples/datasets/default.yaml --out build-igml/datasets/default
#   fewgrasp eval examples/evaluation/appearance_matching.yaml
# Paths are relative to this file.
evaluation:
  dataset: ../../build-igml/datasets/default
  output: ../../build-igml/eval/appearance_matching
  shots: [1, 5]
  splits: [test1, test2, train]
policies:
  - name: IGML-P, no matching (the paper)
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt, appearance_gamma: 0 }
  - name: IGML-P, appearance matching (default)
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt }
decoder:
  plugin: single
