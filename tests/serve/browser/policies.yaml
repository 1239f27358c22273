# The policies the inspect browser test offers (a compare config: only `policies` is read by
# `fewgrasp serve --policies`). Paths are relative to this file.
name: serve_browser_test
dataset: ../../../build/test-serve/tiny
policies:
  - label: IGML-P
    plugin: igml_p
    params: { checkpoint: ../../../plugins/policy/igml/models/igml_p.pt }
    decoder: { plugin: single }
  - label: IGML-PN
    plugin: igml_pn
    params: { checkpoint: ../../../plugins/policy/igml/models/igml_pn.pt }
    decoder: { plugin: single }
