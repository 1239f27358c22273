# Table I's 5-shot columns for the shipped models with more fast-adaptation steps at test than
# the one they were meta-trained with (the paper uses 1; it used 20 for insertion). One step is
# the table1.yaml rows; this file shows what further head updates on the same support images give.
#   fewgrasp dataset generate examples/datasets/default.yaml --out build-igml/datasets/default
#   fewgrasp eval examples/evaluation/inner_steps.yaml
# Paths are relative to this file.
evaluation:
  dataset: ../../build-igml/datasets/default
  output: ../../build-igml/eval/inner_steps
  shots: [5]
  splits: [test1, test2]
policies:
  - name: IGML-P, 5 steps
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt, inner_steps: 5 }
  - name: IGML-P, 10 steps
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt, inner_steps: 10 }
  - name: IGML-PN, 5 steps
    plugin: igml_pn
    params: { checkpoint: ../../plugins/policy/igml/models/igml_pn.pt, inner_steps: 5 }
decoder:
  plugin: single
