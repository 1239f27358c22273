#pragma once
/// @file The parts of the `fewgrasp._fewgrasp` extension module, each adding its classes and
/// functions to the module (module.cpp calls them in order).
#include <pybind11/pybind11.h>

namespace fewgrasp::python {

namespace py = pybind11;

/// Exceptions, cameras, images, grasps, support sets and grasp maps.
void bindCore(py::module_& m);
/// The plugin registry and the policy, decoder and planner kinds.
void bindPlugins(py::module_& m);
/// Reading dataset folders (docs/dataset-format.md).
void bindDataset(py::module_& m);
/// The paper's grid metric and task evaluation.
void bindEvaluation(py::module_& m);

}  // namespace fewgrasp::python
