// The choice of c10d backend, and batch norm whose statistics span the workers, in one process
// (the multi-process behaviour is tested through `fewgrasp train`: tests/plugins/policy/*/
// *_distributed_test.cpp).
#include <filesystem>
#include <functional>
#include <thread>

#include <unistd.h>

#include <gtest/gtest.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/learning/distributed.h"
#include "fewgrasp/learning/distributed_batch_norm.h"

namespace fewgrasp::learning {
namespace {

TEST(CommunicationBackend, AutoIsGlooOnTheCpuAndNcclOnlyWhereItIsBuiltIn) {
  EXPECT_EQ(ProcessGroup::resolve(CommunicationBackend::Auto, torch::Device(torch::kCPU)), CommunicationBackend::Gloo);
  EXPECT_EQ(ProcessGroup::resolve(CommunicationBackend::Gloo, torch::Device(torch::kCPU)), CommunicationBackend::Gloo);
  EXPECT_EQ(ProcessGroup::resolve(CommunicationBackend::Auto, torch::Device(torch::kCUDA, 0)),
            ProcessGroup::ncclAvailable() ? CommunicationBackend::Nccl : CommunicationBackend::Gloo);
}

TEST(CommunicationBackend, NcclWithoutItOrOnTheCpuIsAnErrorSayingWhatToDo) {
  try {
    ProcessGroup::resolve(CommunicationBackend::Nccl, torch::Device(torch::kCPU));
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    const std::string text = e.what();
    EXPECT_EQ(text.find('\n'), std::string::npos) << text;
    if (ProcessGroup::ncclAvailable())
      EXPECT_NE(text.find("NCCL sums tensors on GPUs, but the policy's device is cpu"), std::string::npos) << text;
    else
      EXPECT_NE(text.find("--dist-backend nccl: this fewgrasp was built against a libtorch without NCCL"),
                std::string::npos) << text;
  }
  // Refused before any rendezvous, even for a worker of a run whose peers do not exist.
  DistributedEnvironment env;
  env.world_size = 2;
  env.store_file = "/nonexistent/store";
  EXPECT_THROW(ProcessGroup::join(env, std::chrono::milliseconds(1000), CommunicationBackend::Nccl,
                                  torch::Device(torch::kCPU)),
               InputError);
}

TEST(CommunicationBackend, NamesAreReadAndWrittenAndOthersRefused) {
  for (const char* name : {"auto", "gloo", "nccl"})
    EXPECT_EQ(toString(parseCommunicationBackend(name, "--dist-backend")), name);
  try {
    parseCommunicationBackend("mpi", "--dist-backend");
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--dist-backend = 'mpi': expected auto, gloo or nccl");
  }
}

/// Two ranks of one run in two threads of this process, meeting through a file store: each
/// runs `work(group)` with its own process group.
void onTwoRanks(const std::function<void(ProcessGroup&)>& work) {
  const auto store = std::filesystem::temp_directory_path() / ("fewgrasp_dist_bn_" + std::to_string(::getpid()));
  std::filesystem::remove(store);
  std::exception_ptr errors[2];
  std::vector<std::thread> ranks;
  for (int r = 0; r < 2; ++r)
    ranks.emplace_back([&, r] {
      try {
        DistributedEnvironment env;
        env.rank = r;
        env.world_size = 2;
        env.store_file = store.string();
        const auto group = ProcessGroup::join(env, std::chrono::milliseconds(60000));
        work(*group);
      } catch (...) {
        errors[r] = std::current_exception();
      }
    });
  for (auto& t : ranks) t.join();
  std::filesystem::remove(store);
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

TEST(DistributedBatchNorm, TwoRanksWithHalfTheRowsEachComputeWhatOneBatchNormComputesOnAll) {
  if (!ProcessGroup::available()) GTEST_SKIP() << "built without c10d Gloo";
  torch::manual_seed(4);
  // Rows of unequal share (3 + 2) and a large mean, where a one-pass variance would lose digits.
  const torch::Tensor x = torch::randn({5, 3, 4, 4}) * 2 + 50, upstream = torch::randn({5, 3, 4, 4});
  torch::nn::BatchNorm2d whole(3);
  {
    torch::NoGradGuard no_grad;
    whole->weight.uniform_(0.5, 1.5);
    whole->bias.uniform_(-1, 1);
  }
  const torch::Tensor xw = x.clone().requires_grad_(true);
  const torch::Tensor yw = whole(xw);  // one batch of all rows: also the running statistics to match
  (yw * upstream).sum().backward();

  torch::Tensor y[2], dx[2], dweight[2], dbias[2], mean[2], var[2];
  onTwoRanks([&](ProcessGroup& group) {
    const int r = group.rank();
    const std::int64_t first = r == 0 ? 0 : 3, rows = r == 0 ? 3 : 2;
    torch::nn::BatchNorm2d part(3);
    {
      torch::NoGradGuard no_grad;
      part->weight.copy_(whole->weight);
      part->bias.copy_(whole->bias);
    }
    const torch::Tensor xr = x.narrow(0, first, rows).clone().requires_grad_(true);
    y[r] = distributedBatchNorm(*part, xr, group, "bn");
    (y[r] * upstream.narrow(0, first, rows)).sum().backward();
    // The parameters' gradients are this rank's part: the trainer sums them over the ranks.
    std::vector<torch::Tensor> sums{part->weight.grad(), part->bias.grad()};
    group.allReduceSum(sums, "parameter gradients");
    dx[r] = xr.grad();
    dweight[r] = sums[0];
    dbias[r] = sums[1];
    mean[r] = part->running_mean.clone();
    var[r] = part->running_var.clone();
  });
  const auto close = [](const torch::Tensor& a, const torch::Tensor& b) {
    return (a - b).abs().max().item<double>();
  };
  EXPECT_LT(close(torch::cat({y[0], y[1]}).detach(), yw.detach()), 1e-5);
  EXPECT_LT(close(torch::cat({dx[0], dx[1]}), xw.grad()), 1e-5);
  for (int r = 0; r < 2; ++r) {
    EXPECT_LT(close(dweight[r], whole->weight.grad()), 1e-4);
    EXPECT_LT(close(dbias[r], whole->bias.grad()), 1e-4);
    EXPECT_LT(close(mean[r], whole->running_mean), 1e-5);
    EXPECT_LT(close(var[r], whole->running_var), 1e-4);
  }
  // The check can fail: each rank's own statistics (torch's batch norm on its rows) differ.
  torch::nn::BatchNorm2d alone(3);
  {
    torch::NoGradGuard no_grad;
    alone->weight.copy_(whole->weight);
    alone->bias.copy_(whole->bias);
  }
  EXPECT_GT(close(alone(x.narrow(0, 0, 3)).detach(), y[0].detach()), 1e-2);
}

}  // namespace
}  // namespace fewgrasp::learning
