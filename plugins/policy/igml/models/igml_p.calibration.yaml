# Confidence calibration of the checkpoint beside it; fitted on held-out training examples.
command: fewgrasp calibrate --dataset /work/data/train_heldout --policy igml_p --checkpoint plugins/policy/igml/models/igml_p.pt --decoder single --method platt --shots 5 --branch 0 --max-tasks 12
examples: 72
ece_before: 0.25226019674705136
ece_after: 3.3359813516042891e-05
method: platt
a: 1.5016955050242455
b: 2.401906573169073
