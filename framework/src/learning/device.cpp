#include "fewgrasp/learning/device.h"

#include <algorithm>
#include <cctype>

#include <torch/cuda.h>

#include "fewgrasp/core/error.h"

namespace fewgrasp::learning {

torch::Device parseDevice(const std::string& text) {
  if (text == "cpu") return torch::kCPU;
  const std::string expected = "expected cpu, cuda or cuda:N (N a GPU index)";
  if (text.rfind("cuda", 0) != 0) throw InputError("device = '" + text + "': " + expected);
  int index = -1;
  if (text.size() > 4) {
    const std::string digits = text.substr(5);
    if (text[4] != ':' || digits.empty() || digits.size() > 4 ||
        !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c) != 0; }))
      throw InputError("device = '" + text + "': " + expected);
    index = std::stoi(digits);
  }
  if (!torch::cuda::is_available())
    throw InputError("device = '" + text +
                     "': this libtorch has no usable CUDA (built without it, or no GPU is visible); use device: cpu, or "
                     "build fewgrasp against a CUDA libtorch (-DTorch_DIR=..., docs/igml.md)");
  const int count = int(torch::cuda::device_count());
  if (index >= count)
    throw InputError("device = '" + text + "': only " + std::to_string(count) + " GPU(s) visible (cuda:0 to cuda:" +
                     std::to_string(count - 1) + ")");
  return index < 0 ? torch::Device(torch::kCUDA) : torch::Device(torch::kCUDA, static_cast<c10::DeviceIndex>(index));
}

void declareDevice(plugin::ParamSchema& schema) {
  schema.text("device", std::string("cpu"),
              "where the network's tensors live and run: cpu, cuda (the current GPU; one per worker under --nproc) or "
              "cuda:N; CUDA needs a libtorch built with it");
}

torch::Device deviceForLocalRank(const torch::Device& device, int local_rank) {
  if (!device.is_cuda() || device.has_index()) return device;
  const int count = std::max<int>(1, int(torch::cuda::device_count()));
  return torch::Device(torch::kCUDA, static_cast<c10::DeviceIndex>(local_rank % count));
}

std::string toString(const torch::Device& device) {
  if (device.is_cpu()) return "cpu";
  return device.str();
}

}  // namespace fewgrasp::learning
