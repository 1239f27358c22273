#pragma once
/// @file Python keyword arguments as validated plugin parameters, through the same schema
/// check as a pipeline file's `params:` map (unknown names, types, ranges, required ones).
#include <string>

#include <pybind11/pybind11.h>

#include "fewgrasp/plugin/params.h"

namespace fewgrasp::python {

namespace py = pybind11;

/// `kwargs` (str -> bool, int, float, str, os.PathLike or a list of those) checked against
/// `schema`; defaults fill the rest and relative paths resolve against the working folder.
/// Throws fewgrasp's ValidationError listing every problem as "<what>: <name>: <message>".
plugin::Params paramsFromKwargs(const plugin::ParamSchema& schema, const py::dict& kwargs, const std::string& what);

}  // namespace fewgrasp::python
