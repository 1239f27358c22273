# Confidence calibration of the checkpoint beside it; fitted on held-out training examples.
# The checkpoint named below is byte for byte the igml_p.pt beside this file (copied there after the fit).
command: fewgrasp calibrate --dataset build-igml/datasets/default --policy igml_p --checkpoint /work/data/igml_p_stage3.pt --decoder single --method platt --shots 5 --branch 0
examples: 300
ece_before: 0.2196258403112491
ece_after: 0.018994589962459313
method: platt
a: 1.3256425069741093
b: 1.2429017071892485
