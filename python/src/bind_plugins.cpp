// The plugin registry and the policy, decoder and planner kinds.
#include <memory>

#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "fewgrasp/decoder/decoder.h"
#include "fewgrasp/planning/motion_planner.h"
#include "fewgrasp/plugin/registry.h"
#include "fewgrasp/policy/policy.h"
#include "plugin_params.h"

namespace fewgrasp::python {
namespace {

// One registry per process over the default search path (the plugin folder beside
// libfewgrasp.so, then FEWGRASP_PLUGIN_PATH), made on first use as the CLI does. Never
// destroyed: instances keep their libraries open themselves, and destroying it at interpreter
// exit would race with Python's own teardown.
const plugin::Registry& registry() {
  static const plugin::Registry* r = new plugin::Registry(plugin::Registry::fromDefaultPath());
  return *r;
}

template <typename Interface>
std::shared_ptr<Interface> load(const std::string& name, const py::kwargs& kwargs) {
  const plugin::PluginEntry& e = registry().find(plugin::KindOf<Interface>::value, name);
  const plugin::Params params = paramsFromKwargs(e.registration.params, kwargs, name);
  // Torch-backed plugins may run for seconds: let other Python threads go on meanwhile.
  py::gil_scoped_release release;
  return registry().create<Interface>(name, params);
}

py::dict policyInfo(const Policy& p) {
  const PolicyInfo i = p.info();
  py::dict d;
  d["encoding"] = i.encoding == MapEncoding::GraspPrimitives ? "grasp_primitives" : "quality_angle_width";
  d["branches"] = i.branches;
  d["needs_support"] = i.needs_support;
  return d;
}

py::dict legDict(const planning::LegTrajectory& leg) {
  const py::ssize_t n = py::ssize_t(leg.points.size());
  py::array_t<double> t(n), q(std::vector<py::ssize_t>{n, 6}), qd(std::vector<py::ssize_t>{n, 6}), opening(n);
  auto tt = t.mutable_unchecked<1>(), oo = opening.mutable_unchecked<1>();
  auto qq = q.mutable_unchecked<2>(), dd = qd.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& p = leg.points[std::size_t(i)];
    tt(i) = p.time;
    oo(i) = p.opening;
    for (int j = 0; j < 6; ++j) {
      qq(i, j) = p.q[j];
      dd(i, j) = p.qd[j];
    }
  }
  py::dict d;
  d["name"] = leg.name;
  d["time"] = t;
  d["q"] = q;
  d["qd"] = qd;
  d["opening"] = opening;
  return d;
}

}  // namespace

void bindPlugins(py::module_& m) {
  m.def("plugins", [] {
    std::vector<std::tuple<std::string, std::string, std::string>> out;
    for (const plugin::PluginEntry* e : registry().entries())
      out.emplace_back(plugin::toString(e->registration.kind), e->registration.name, e->library.string());
    return out;
  }, "Every plugin found: (kind, name, library)");
  m.def("plugin_parameters", [](const std::string& name) {
    const plugin::PluginEntry& e = registry().findAnyKind(name);
    std::vector<std::tuple<std::string, std::string, std::string, std::string>> out;
    for (const plugin::ParamSpec& s : e.registration.params.specs())
      out.emplace_back(s.name, s.expectation(), s.default_value ? plugin::toString(*s.default_value) : std::string("(required)"), s.doc);
    return out;
  }, py::arg("name"), "A plugin's parameters: (name, expected value, default, doc), as `fewgrasp plugins show`");

  py::class_<Policy, std::shared_ptr<Policy>>(m, "Policy", "A grasp policy plugin (used from one thread at a time)")
      .def_property_readonly("info", &policyInfo, "encoding, branches, needs_support")
      .def("adapt", &Policy::adapt, py::arg("support"), py::call_guard<py::gil_scoped_release>(),
           "Fast adaptation on the demonstrations; replaces any earlier adaptation")
      .def("reset", &Policy::reset, py::call_guard<py::gil_scoped_release>(), "Back to the meta-policy")
      .def("predict", &Policy::predict, py::arg("image"), py::call_guard<py::gil_scoped_release>(),
           "GraspMaps for one RgbdImage from the current weights");
  m.def("load_policy", &load<Policy>, py::arg("name"),
        "A policy plugin by name; keyword arguments are its parameters (`fewgrasp plugins show NAME`)");

  py::class_<Decoder, std::shared_ptr<Decoder>>(m, "Decoder", "A decoder plugin: grasp maps to grasps")
      .def("decode", &Decoder::decode, py::arg("maps"), py::arg("image"), py::call_guard<py::gil_scoped_release>(),
           "DecodedGrasps for maps predicted on image, best first within each branch");
  m.def("load_decoder", &load<Decoder>, py::arg("name"), "A decoder plugin by name; keyword arguments are its parameters");

  py::class_<planning::PickPlacePlan>(m, "PickPlacePlan", "A planned pick and place, or why there is none")
      .def_property_readonly("ok", &planning::PickPlacePlan::ok)
      .def_property_readonly("status", [](const planning::PickPlacePlan& p) { return planning::toString(p.status); })
      .def_readonly("reason", &planning::PickPlacePlan::reason)
      .def_readonly("failed_leg", &planning::PickPlacePlan::failed_leg)
      .def_readonly("planning_seconds", &planning::PickPlacePlan::planning_seconds)
      .def_readonly("tcp_path_length", &planning::PickPlacePlan::tcp_path_length)
      .def_readonly("joint_path_length", &planning::PickPlacePlan::joint_path_length)
      .def_property_readonly("legs", [](const planning::PickPlacePlan& p) {
        py::list legs;
        for (const auto& l : p.legs) legs.append(legDict(l));
        return legs;
      }, "per leg: name, time (N,), q (N, 6) rad, qd (N, 6) rad/s, opening (N,) m");

  py::class_<MotionPlanner, std::shared_ptr<MotionPlanner>>(m, "Planner", "A motion planner plugin (thread safe)")
      .def("describe", &MotionPlanner::describe)
      .def("plan",
           [](const MotionPlanner& planner, const InstanceGrasp& grasp, const RgbdImage* scene, const py::object& start,
              const py::object& place, bool approach_only, std::uint64_t seed) {
             planning::PickPlaceRequest r;
             r.grasp = grasp;
             r.scene = scene;
             if (!start.is_none()) r.start = vectorFromArray(py::array::ensure(start), 6, "start");
             if (!place.is_none()) r.place = vectorFromArray(py::array::ensure(place), 3, "place");
             r.approach_only = approach_only;
             r.seed = seed;
             py::gil_scoped_release release;
             return planner.planPickPlace(r);
           },
           py::arg("grasp"), py::arg("scene") = nullptr, py::arg("start") = py::none(), py::arg("place") = py::none(),
           py::arg("approach_only") = false, py::arg("seed") = 0,
           "Plans home -> pre-grasp -> descend -> close -> lift -> transport -> place for an InstanceGrasp "
           "(a DecodedGrasp's .robot); scene: the RgbdImage whose heightmap gives the obstacles");
  m.def("load_planner", &load<MotionPlanner>, py::arg("name"), "A planner plugin by name; keyword arguments are its parameters");
}

}  // namespace fewgrasp::python
