// Reading dataset folders (docs/dataset-format.md): index, tasks, examples, labels.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "arrays.h"
#include "bindings.h"
#include "fewgrasp/dataset/check.h"
#include "fewgrasp/dataset/dataset.h"

namespace fewgrasp::python {

void bindDataset(py::module_& m) {
  using namespace fewgrasp::dataset;

  py::class_<GraspLabel>(m, "GraspLabel", "A labelled grasp: pixels, part, designated point, optional p2")
      .def_readonly("grasp", &GraspLabel::grasp)
      .def_readonly("part", &GraspLabel::part)
      .def_readonly("point", &GraspLabel::point)
      .def_property_readonly("p2", [](const GraspLabel& g) -> py::object {
        if (!g.second_point_px) return py::none();
        return arrayFromVector(*g.second_point_px);
      });

  py::class_<ObjectLabel>(m, "ObjectLabel", "Everything labelled about one object of a scene")
      .def_readonly("object_id", &ObjectLabel::object_id)
      .def_readonly("family", &ObjectLabel::family)
      .def_readonly("branch", &ObjectLabel::branch, "0 = o1, 1 = o2, -1 = distractor")
      .def_readonly("instance", &ObjectLabel::instance)
      .def_readonly("grasps", &ObjectLabel::grasps)
      .def_readonly("good_grasps", &ObjectLabel::good_grasps)
      .def_readonly("target_grasps", &ObjectLabel::target_grasps)
      .def_readonly("visible_fraction", &ObjectLabel::visible_fraction)
      .def_property_readonly("mask", [](const ObjectLabel& o) { return arrayFromMat(o.mask); }, "uint8 (H, W), 255 on the object");

  py::class_<ExampleData>(m, "ExampleData", "One loaded example: the RGB-D image and every label")
      .def_readonly("id", &ExampleData::id)
      .def_property_readonly("clutter", [](const ExampleData& e) { return toString(e.clutter); })
      .def_readonly("noise", &ExampleData::noise)
      .def_readonly("image", &ExampleData::image)
      .def_readonly("objects", &ExampleData::objects)
      .def("target", [](const ExampleData& e, int branch) -> const ObjectLabel* { return e.target(branch); },
           py::arg("branch"), py::return_value_policy::reference_internal, "The object of a branch, or None")
      .def("distractor_ids", &ExampleData::distractorIds)
      .def("demonstration", &ExampleData::demonstration, py::arg("branch"))
      .def("to_support_example", &ExampleData::toSupportExample);

  py::class_<Example>(m, "Example", "One example on disk; load(camera) reads and checks it")
      .def_readonly("id", &Example::id)
      .def_readonly("rgb", &Example::rgb)
      .def_readonly("depth", &Example::depth)
      .def_readonly("instances", &Example::instances)
      .def_readonly("label", &Example::label)
      .def("load", &Example::load, py::arg("camera"));

  py::class_<Task>(m, "Task", "One instance-grasping task: targets o1, o2 and its example lists")
      .def_readonly("id", &Task::id)
      .def_readonly("split", &Task::split)
      .def_readonly("targets", &Task::targets)
      .def_readonly("target_points", &Task::target_points)
      .def_property_readonly("clutter", [](const Task& t) { return toString(t.clutter); })
      .def_readonly("noise", &Task::noise)
      .def_readonly("support_distractors", &Task::support_distractors)
      .def_readonly("support", &Task::support)
      .def_readonly("query", &Task::query)
      .def_readonly("training", &Task::training)
      .def_readonly("held_out", &Task::held_out)
      .def("support_set", &Task::supportSet, py::arg("shots"), py::arg("camera"),
           "The first `shots` support examples as a SupportSet");

  py::class_<ObjectInfo>(m, "ObjectInfo")
      .def_readonly("id", &ObjectInfo::id)
      .def_readonly("family", &ObjectInfo::family)
      .def_readonly("pool", &ObjectInfo::pool);

  py::class_<Dataset>(m, "Dataset", "A dataset folder opened for reading (index files only; examples load on demand)")
      .def(py::init(&Dataset::open), py::arg("path"))
      .def_property_readonly("root", &Dataset::root)
      .def_property_readonly("name", [](const Dataset& d) { return d.info().name; })
      .def_property_readonly("camera", &Dataset::camera)
      .def("splits", &Dataset::splits)
      .def("tasks", &Dataset::tasks, py::arg("split"), py::return_value_policy::reference_internal)
      .def("task", &Dataset::task, py::arg("split"), py::arg("id"), py::return_value_policy::reference_internal)
      .def_property_readonly("objects", &Dataset::objects)
      .def("load", [](const Dataset& d, const Example& e) { return e.load(d.camera()); }, py::arg("example"),
           "An example loaded with the dataset's camera")
      .def("support_set", [](const Dataset& d, const Task& t, int shots) { return t.supportSet(shots, d.camera()); },
           py::arg("task"), py::arg("shots"));

  m.def("check_dataset", [](const std::filesystem::path& dir) {
    const CheckReport r = check(dir, false);
    std::vector<std::string> problems;
    for (const auto& p : r.problems) problems.push_back(p.format());
    return problems;
  }, py::arg("path"), "Every problem of a dataset folder, one line each (empty: `fewgrasp dataset check` says ok)");
}

}  // namespace fewgrasp::python
