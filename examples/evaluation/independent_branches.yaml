# Table I for the shipped models decoded as the paper does: each branch's argmax on its own
# (branch_separation_cells: 0). table1.yaml uses the single decoder's default of 4 cells, which
# keeps o1 and o2 on different objects; this file shows what that separation adds.
#   fewgrasp dataset generate examples/datasets/default.yaml --out build-igml/datasets/default
#   fewgrasp eval examples/evaluation/independent_branches.yaml
# Paths are relative to this file.
evaluation:
  dataset: ../../build-igml/datasets/default
  output: ../../build-igml/eval/independent_branches
  shots: [1, 5]
  splits: [test1, test2, train]
policies:
  - name: IGML-P, independent branches
    plugin: igml_p
    params: { checkpoint: ../../plugins/policy/igml/models/igml_p.pt }
  - name: IGML-PN, independent branches
    plugin: igml_pn
    params: { checkpoint: ../../plugins/policy/igml/models/igml_pn.pt }
decoder:
  plugin: single
  params: { branch_separation_cells: 0 }
