// The `fewgrasp._fewgrasp` extension module; `import fewgrasp` re-exports it (docs/python.md).
#include "bindings.h"

PYBIND11_MODULE(_fewgrasp, m) {
  m.doc() = "fewgrasp: few-shot instance grasping (C++ core), numpy arrays in and out";
  fewgrasp::python::bindCore(m);
  fewgrasp::python::bindPlugins(m);
  fewgrasp::python::bindDataset(m);
  fewgrasp::python::bindEvaluation(m);
}
