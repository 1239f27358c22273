# Table I of the paper for the shipped IGML-P and IGML-PN: success by the paper's metric
# (position and width within 2 cells, rotation within 24 degrees, o1 and o2 both right)
# on Test Sets 1 and 2 (N / C / D), the noise tasks and the held-out examples of the
# training tasks ("Trained"), 1-shot and 5-shot. The single decoder keeps o1 and o2 at least
# 4 cells apart (its default; the paper's independent branches: independent_branches.yaml).
#   fewgrasp dataset generate examples/datasets/default.yaml --out build-igml/datasets/default
#   fewgrasp eval examples/evaluation/table1.yaml
# Paths are relative to this file.
evaluation:
  dataset: ../../build-igml/datasets/default
  output: ../../build-igml/eval/table1
  shots: [1, 5]
  splits: [test1, test2, noise, train, val_unseen, test1_unseen, test2_unseen]
policies:
  - name: IGML-P
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt }
  - name: IGML-PN
    plugin: igml_pn
    params: { checkpoint: ../../plugins/policy/igml/models/igml_pn.pt }
decoder:
  plugin: single
