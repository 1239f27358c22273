// The paper's grid metric (evaluation/metric.h) and evaluating a policy on a dataset task.
#include <pybind11/stl.h>

#include "bindings.h"
#include "fewgrasp/evaluation/metric.h"
#include "fewgrasp/evaluation/task_evaluation.h"

namespace fewgrasp::python {

void bindEvaluation(py::module_& m) {
  using namespace fewgrasp::evaluation;

  py::class_<GraspTolerance>(m, "GraspTolerance", "Tolerances of the grid metric (2 cells, 2 cells, 24 degrees)")
      .def(py::init([](double position_cells, double width_cells, double angle_deg) {
             GraspTolerance t{position_cells, width_cells, angle_deg};
             t.validate();
             return t;
           }),
           py::arg("position_cells") = 2.0, py::arg("width_cells") = 2.0, py::arg("angle_deg") = 24.0)
      .def_readonly("position_cells", &GraspTolerance::position_cells)
      .def_readonly("width_cells", &GraspTolerance::width_cells)
      .def_readonly("angle_deg", &GraspTolerance::angle_deg);

  py::class_<BranchJudgement>(m, "BranchJudgement", "How one branch's prediction was judged, with its errors")
      .def_property_readonly("status", [](const BranchJudgement& j) { return toString(j.status); })
      .def_property_readonly("correct", &BranchJudgement::correct)
      .def_readonly("position_error_cells", &BranchJudgement::position_error_cells)
      .def_readonly("angle_error_deg", &BranchJudgement::angle_error_deg)
      .def_readonly("width_error_cells", &BranchJudgement::width_error_cells);

  m.def("judge_branch", &judgeBranch, py::arg("prediction"), py::arg("truths"), py::arg("others") = std::vector<PlanarGrasp>{},
        py::arg("cell_px"), py::arg("tolerance") = GraspTolerance{},
        "The paper's metric for one branch: prediction (PlanarGrasp or None) against its true grasps; "
        "cell_px = image width / 28");

  py::class_<ExampleResult>(m, "ExampleResult", "One query example of a task, judged")
      .def_readonly("example_id", &ExampleResult::example_id)
      .def_readonly("predictions", &ExampleResult::predictions)
      .def_readonly("truths", &ExampleResult::truths)
      .def_property_readonly("branches", [](const ExampleResult& e) { return e.judgement.branches; })
      .def_property_readonly("success", [](const ExampleResult& e) { return e.judgement.success(); });

  py::class_<TaskResult>(m, "TaskResult", "A task's query examples after adapting on its first `shots` support examples")
      .def_readonly("task_id", &TaskResult::task_id)
      .def_readonly("shots", &TaskResult::shots)
      .def_readonly("examples", &TaskResult::examples)
      .def_property_readonly("successes", &TaskResult::successes);

  m.def("evaluate_task",
        [](Policy& policy, const dataset::Dataset& data, const dataset::Task& task, int shots, const Decoder* decoder) {
          py::gil_scoped_release release;
          return evaluateTask(policy, task, shots, data.camera(), decoder);
        },
        py::arg("policy"), py::arg("dataset"), py::arg("task"), py::arg("shots"), py::arg("decoder") = nullptr,
        "Adapts on the task's first `shots` support examples and judges every query (as `fewgrasp eval` per task)");
}

}  // namespace fewgrasp::python
