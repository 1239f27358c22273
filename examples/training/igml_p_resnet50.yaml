# The authors' configuration: ResNet-50-40 backbone, batch-statistics batch norm, head 256,
# second-order MAML with inner lr 0.06 and Adam 0.0015 (REFERENCE §1). Far too slow to train on
# the 2-core development machine (see docs/RESULTS.md for the measured step time); kept so that
# it can be trained elsewhere with the same command.
seed: 1
output: ../../build-igml/train/igml_p_resnet50
policy:
  plugin: igml_p
  params:
    backbone: resnet50_40
    norm: batch
    head_channels: 256
    inner_lr: 0.06
training:
  dataset: ../../build-igml/datasets/default
  steps: 68600            # 700 epochs of 98 tasks
  meta_lr: 0.0015
  second_order: true
