"""fewgrasp: few-shot instance grasping, the C++ core with numpy arrays in and out.

    import fewgrasp as fg
    policy = fg.load_policy("igml_p", checkpoint="plugins/policy/igml/models/igml_p.pt")
    data = fg.Dataset("build-igml/datasets/default")
    task = data.tasks("test1")[0]
    policy.adapt(data.support_set(task, shots=5))
    query = data.load(task.query[0])
    maps = policy.predict(query.image)          # fg.GraspMaps; maps.to_array() is numpy
    grasps = fg.load_decoder("single").decode(maps, query.image)

Guide: docs/python.md. Every plugin's parameters: fg.plugin_parameters(name).
"""
from ._fewgrasp import *  # noqa: F401,F403
from ._fewgrasp import __doc__ as _module_doc  # noqa: F401
