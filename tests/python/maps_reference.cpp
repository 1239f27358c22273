// The C++ side of the Python bindings' agreement test (test_bindings.py): adapts a policy on a
// dataset task's first support examples through the C++ API, predicts the task's first query and
// writes the maps as a float32 .npy file of shape (branches, channels, h, w), so that pytest can
// compare them with what `import fewgrasp` gives for the same inputs.
//   python_maps_reference DATASET SPLIT TASK_INDEX SHOTS CHECKPOINT OUT.npy
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "fewgrasp/dataset/dataset.h"
#include "fewgrasp/plugin/registry.h"
#include "fewgrasp/policy/policy.h"

namespace {

// numpy's .npy format, version 1.0: magic, header length, a dict padded to 64 bytes, data.
void writeNpy(const std::string& file, const fewgrasp::GraspMaps& maps) {
  std::ostringstream shape;
  shape << "(" << maps.branches.size() << ", " << maps.branches.at(0).size() << ", " << maps.rows() << ", "
        << maps.cols() << ")";
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': " + shape.str() + ", }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::ofstream out(file, std::ios::binary);
  out.write("\x93NUMPY\x01\x00", 8);
  const std::uint16_t len = std::uint16_t(header.size());
  const char len_le[2] = {char(len & 0xff), char(len >> 8)};
  out.write(len_le, 2);
  out.write(header.data(), std::streamsize(header.size()));
  for (const auto& branch : maps.branches)
    for (const cv::Mat& m : branch) {
      const cv::Mat c = m.isContinuous() ? m : m.clone();
      out.write(reinterpret_cast<const char*>(c.data), std::streamsize(c.total() * sizeof(float)));
    }
  if (!out) throw std::runtime_error("cannot write " + file);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 7) {
    std::cerr << "usage: python_maps_reference DATASET SPLIT TASK_INDEX SHOTS CHECKPOINT OUT.npy\n";
    return 2;
  }
  try {
    using namespace fewgrasp;
    const auto data = dataset::Dataset::open(argv[1]);
    const dataset::Task& task = data.tasks(argv[2]).at(std::stoul(argv[3]));
    const auto registry = plugin::Registry::fromDefaultPath();
    const plugin::PluginEntry& e = registry.find(plugin::PluginKind::Policy, "igml_p");
    plugin::Params params = plugin::Params::defaults(e.registration.params);
    params.set("checkpoint", std::string(argv[5]));
    params.set("threads", std::int64_t(1));
    auto policy = registry.create<Policy>("igml_p", params);
    policy->adapt(task.supportSet(std::stoi(argv[4]), data.camera()));
    const dataset::ExampleData query = task.query.at(0).load(data.camera());
    writeNpy(argv[6], policy->predict(query.image));
    return 0;
  } catch (const std::exception& ex) {
    std::cerr << "python_maps_reference: " << ex.what() << "\n";
    return 1;
  }
}
