// The `device` parameter: cpu, cuda and cuda:N are read, anything else is an error naming the
// value, and CUDA on a libtorch without it is a clear error rather than a crash at the first
// tensor. Checkpoints hold CPU tensors whatever device they came from.
#include <filesystem>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <torch/cuda.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/learning/checkpoint.h"
#include "fewgrasp/learning/device.h"

namespace fewgrasp::learning {
namespace {

using ::testing::HasSubstr;

std::string errorOf(const std::string& text) {
  try {
    parseDevice(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Device, CpuIsTheCpu) { EXPECT_TRUE(parseDevice("cpu").is_cpu()); }

TEST(Device, TextThatIsNoDeviceNamesTheValueAndTheForms) {
  for (const std::string bad : {"gpu", "CUDA", "cuda0", "cuda:", "cuda:x", "cuda:-1", ""}) {
    const std::string e = errorOf(bad);
    EXPECT_THAT(e, HasSubstr("device = '" + bad + "'")) << bad;
    EXPECT_THAT(e, HasSubstr("expected cpu, cuda or cuda:N")) << bad;
  }
}

TEST(Device, CudaOnALibtorchWithoutItIsAClearError) {
  if (torch::cuda::is_available()) GTEST_SKIP() << "this libtorch has CUDA";
  for (const std::string cuda : {"cuda", "cuda:0", "cuda:3"})
    EXPECT_THAT(errorOf(cuda), HasSubstr("this libtorch has no usable CUDA")) << cuda;
}

TEST(Device, CudaIndexBeyondTheVisibleGpusIsAnError) {
  if (!torch::cuda::is_available()) GTEST_SKIP() << "no CUDA";
  EXPECT_THAT(errorOf("cuda:999"), HasSubstr("GPU(s) visible"));
  EXPECT_TRUE(parseDevice("cuda:0").is_cuda());
}

TEST(Device, LocalRanksShareOutTheGpusAndKeepTheCpu) {
  EXPECT_TRUE(deviceForLocalRank(torch::kCPU, 3).is_cpu());
  const torch::Device fixed(torch::kCUDA, 1);
  EXPECT_EQ(deviceForLocalRank(fixed, 0), fixed);  // an explicit index is kept
  EXPECT_EQ(toString(torch::Device(torch::kCPU)), "cpu");
  EXPECT_EQ(toString(fixed), "cuda:1");
}

TEST(Device, CheckpointTensorsComeBackOnTheCpu) {
  const auto file = std::filesystem::temp_directory_path() / ("fewgrasp_device_" + std::to_string(::getpid()) + ".pt");
  Checkpoint c;
  const torch::Device where = torch::cuda::is_available() ? torch::Device(torch::kCUDA, 0) : torch::Device(torch::kCPU);
  c.tensors.emplace_back("w", torch::arange(6, torch::TensorOptions(torch::kFloat32).device(where)).view({2, 3}));
  saveCheckpoint(file, c);
  const Checkpoint back = loadCheckpoint(file);
  std::filesystem::remove(file);
  EXPECT_TRUE(back.tensor("w").is_cpu());
  EXPECT_TRUE(torch::equal(back.tensor("w"), torch::arange(6, torch::kFloat32).view({2, 3})));
}

}  // namespace
}  // namespace fewgrasp::learning
