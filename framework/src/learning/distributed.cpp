#include "fewgrasp/learning/distributed.h"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <optional>

#include <torch/autograd.h>

#include "fewgrasp/core/error.h"

#ifdef FEWGRASP_HAVE_GLOO
#include <torch/csrc/distributed/c10d/FileStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#endif
// NCCL: only in a build against a CUDA libtorch whose c10d has it (framework/CMakeLists.txt
// defines FEWGRASP_HAVE_NCCL and USE_C10D_NCCL then). Debian's libtorch ships the header but
// not the code (its ProcessGroupNCCL.hpp is empty without USE_C10D_NCCL, and libtorch_cpu
// has no ProcessGroupNCCL symbol), so there this part is left out.
#ifdef FEWGRASP_HAVE_NCCL
#include <torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp>
#endif

namespace fewgrasp::learning {
namespace {

/// The variable's value, or nullopt when unset or empty.
std::optional<std::string> env(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) return std::nullopt;
  return std::string(v);
}

int envInteger(const char* name, int fallback, long lo, long hi) {
  const auto text = env(name);
  if (!text) return fallback;
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text->c_str(), &end, 10);
  if (errno || end == text->c_str() || *end || v < lo || v > hi)
    throw InputError("environment variable " + std::string(name) + " = '" + *text + "': expected an integer in [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return int(v);
}

/// The first line of an exception's text, without c10's backtrace.
std::string firstLine(const std::exception& e) {
  std::string text;
  if (const auto* c = dynamic_cast<const c10::Error*>(&e)) text = c->what_without_backtrace();
  else text = e.what();
  const auto nl = text.find('\n');
  return nl == std::string::npos ? text : text.substr(0, nl);
}

}  // namespace

CommunicationBackend parseCommunicationBackend(const std::string& text, const std::string& what) {
  if (text == "auto") return CommunicationBackend::Auto;
  if (text == "gloo") return CommunicationBackend::Gloo;
  if (text == "nccl") return CommunicationBackend::Nccl;
  throw InputError(what + " = '" + text + "': expected auto, gloo or nccl");
}

std::string toString(CommunicationBackend backend) {
  switch (backend) {
    case CommunicationBackend::Auto: return "auto";
    case CommunicationBackend::Gloo: return "gloo";
    case CommunicationBackend::Nccl: return "nccl";
  }
  return "auto";
}

DistributedEnvironment DistributedEnvironment::fromEnvironment() {
  DistributedEnvironment d;
  d.world_size = envInteger("WORLD_SIZE", 1, 1, 1 << 16);
  d.rank = envInteger("RANK", 0, 0, d.world_size - 1);
  d.local_rank = envInteger("LOCAL_RANK", d.rank, 0, 1 << 16);
  d.store_file = env("FEWGRASP_STORE_FILE").value_or("");
  d.master_addr = env("MASTER_ADDR").value_or("");
  d.master_port = envInteger("MASTER_PORT", 0, 1, 65535);
  if (d.distributed() && d.store_file.empty() && (d.master_addr.empty() || d.master_port == 0))
    throw InputError("WORLD_SIZE = " + std::to_string(d.world_size) +
                     ": expected MASTER_ADDR and MASTER_PORT (rank 0's TCP store) or FEWGRASP_STORE_FILE (a file "
                     "store) to be set as well");
  return d;
}

struct ProcessGroup::Backend {
  /// Where the flat buffer of a collective lives: the CPU for Gloo, the worker's GPU for NCCL.
  torch::Device buffer_device{torch::kCPU};
#ifdef FEWGRASP_HAVE_GLOO
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> gloo;
#endif
#ifdef FEWGRASP_HAVE_NCCL
  c10::intrusive_ptr<c10d::ProcessGroupNCCL> nccl;
#endif
};

#ifdef FEWGRASP_HAVE_GLOO
bool ProcessGroup::available() { return true; }
#else
bool ProcessGroup::available() { return false; }
#endif
#ifdef FEWGRASP_HAVE_NCCL
bool ProcessGroup::ncclAvailable() { return true; }
#else
bool ProcessGroup::ncclAvailable() { return false; }
#endif

ProcessGroup::ProcessGroup(int rank, int size, std::unique_ptr<Backend> backend, std::chrono::milliseconds timeout,
                           CommunicationBackend kind)
    : rank_(rank), size_(size), backend_(std::move(backend)), timeout_(timeout), backend_kind_(kind) {}

ProcessGroup::~ProcessGroup() = default;

CommunicationBackend ProcessGroup::resolve(CommunicationBackend backend, const torch::Device& device) {
  switch (backend) {
    case CommunicationBackend::Auto:
      return device.is_cuda() && ncclAvailable() ? CommunicationBackend::Nccl : CommunicationBackend::Gloo;
    case CommunicationBackend::Gloo: return backend;
    case CommunicationBackend::Nccl:
      if (!ncclAvailable())
        throw InputError("--dist-backend nccl: this fewgrasp was built against a libtorch without NCCL (Debian's is "
                         "CPU-only); use gloo or auto, or build against a CUDA libtorch (-DTorch_DIR=..., docs/igml.md)");
      if (!device.is_cuda())
        throw InputError("--dist-backend nccl: NCCL sums tensors on GPUs, but the policy's device is " + device.str() +
                         "; use gloo or auto, or set device: cuda");
      return backend;
  }
  return CommunicationBackend::Gloo;
}

std::unique_ptr<ProcessGroup> ProcessGroup::join(const DistributedEnvironment& e, std::chrono::milliseconds timeout) {
  return join(e, timeout, CommunicationBackend::Gloo, torch::Device(torch::kCPU));
}

std::unique_ptr<ProcessGroup> ProcessGroup::join(const DistributedEnvironment& e, std::chrono::milliseconds timeout,
                                                 CommunicationBackend requested, const torch::Device& device) {
  const CommunicationBackend kind = resolve(requested, device);
  if (!e.distributed()) return std::unique_ptr<ProcessGroup>(new ProcessGroup(0, 1, nullptr, timeout, kind));
  const std::string who = "rank " + std::to_string(e.rank) + " of " + std::to_string(e.world_size);
#ifdef FEWGRASP_HAVE_GLOO
  auto backend = std::make_unique<Backend>();
  const std::string where = e.store_file.empty() ? "the TCP store at " + e.master_addr + ":" + std::to_string(e.master_port)
                                                 : "the file store " + e.store_file;
  try {
    if (!e.store_file.empty()) {
      backend->store = c10::make_intrusive<c10d::FileStore>(e.store_file, e.world_size);
      backend->store->setTimeout(timeout);
    } else {
      c10d::TCPStoreOptions o;
      o.port = std::uint16_t(e.master_port);
      o.isServer = e.rank == 0;
      o.numWorkers = std::size_t(e.world_size);
      o.waitWorkers = true;
      o.timeout = timeout;
      backend->store = c10::make_intrusive<c10d::TCPStore>(e.master_addr, o);
    }
#ifdef FEWGRASP_HAVE_NCCL
    if (kind == CommunicationBackend::Nccl) {
      // NCCL finds the others through the same store; each rank sums on its own GPU.
      auto options = c10d::ProcessGroupNCCL::Options::create();
      options->timeout = timeout;
      backend->nccl = c10::make_intrusive<c10d::ProcessGroupNCCL>(backend->store, e.rank, e.world_size, options);
      backend->buffer_device = device;
      return std::unique_ptr<ProcessGroup>(new ProcessGroup(e.rank, e.world_size, std::move(backend), timeout, kind));
    }
#endif
    auto options = c10d::ProcessGroupGloo::Options::create(timeout);
    const auto ifname = std::getenv("GLOO_SOCKET_IFNAME");
    // Bind where the others can reach this worker: the interface named by GLOO_SOCKET_IFNAME (as
    // in PyTorch), the loopback when the run is on this machine, else this host's address.
    if (ifname && *ifname) options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(ifname));
    else if (e.master_addr.empty() || e.master_addr == "127.0.0.1" || e.master_addr == "localhost")
      options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1"));
    else options->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
    options->threads = 1;  // one collective in flight at a time
    backend->gloo = c10::make_intrusive<c10d::ProcessGroupGloo>(backend->store, e.rank, e.world_size, options);
  } catch (const std::exception& x) {
    throw DistributedError("distributed training, " + who + ": could not join the others through " + where +
                           " within " + std::to_string(timeout.count() / 1000) + " s: " + firstLine(x));
  }
  return std::unique_ptr<ProcessGroup>(new ProcessGroup(e.rank, e.world_size, std::move(backend), timeout, kind));
#else
  throw DistributedError("distributed training, " + who +
                         ": this fewgrasp was built without c10d's Gloo backend (CMake found no gloo/ headers; on "
                         "Debian install libgloo-dev and re-run cmake)");
#endif
}

void ProcessGroup::allReduceSum(std::vector<torch::Tensor>& tensors, const std::string& what) {
  run(tensors, what, true, 0);
}

namespace {

/// y = the sum over the ranks of x; its backward sums the incoming gradient over the ranks too
/// (the derivative of every rank's share of the loss with respect to this rank's x).
struct DifferentiableSum : public torch::autograd::Function<DifferentiableSum> {
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& x, ProcessGroup* group,
                               const std::string& what) {
    // The group outlives the graph (the trainer owns both); kept as an address because saved_data
    // holds IValues only.
    ctx->saved_data["group"] = static_cast<std::int64_t>(reinterpret_cast<std::intptr_t>(group));
    ctx->saved_data["what"] = what;
    std::vector<torch::Tensor> t{x.detach().clone()};
    group->allReduceSum(t, what);
    return t[0];
  }
  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    auto* group = reinterpret_cast<ProcessGroup*>(static_cast<std::intptr_t>(ctx->saved_data["group"].toInt()));
    std::vector<torch::Tensor> g{grads[0].detach().clone()};
    group->allReduceSum(g, "gradient of the " + ctx->saved_data["what"].toStringRef());
    return {g[0], torch::Tensor(), torch::Tensor()};
  }
};

}  // namespace

torch::Tensor ProcessGroup::differentiableSum(const torch::Tensor& tensor, const std::string& what) {
  if (size_ == 1) return tensor;
  return DifferentiableSum::apply(tensor, this, what);
}

void ProcessGroup::broadcast(std::vector<torch::Tensor>& tensors, const std::string& what, int root) {
  run(tensors, what, false, root);
}

void ProcessGroup::run(std::vector<torch::Tensor>& tensors, const std::string& what, bool reduce, int root) {
  if (size_ == 1 || tensors.empty()) return;
  torch::NoGradGuard no_grad;
  const auto t0 = std::chrono::steady_clock::now();
  // One flat buffer: one round trip. With Gloo it is on the CPU, whose path serves tensors of
  // any device; with NCCL on this worker's GPU. Float64 stays float64 (batch statistics), the
  // rest travels as float32.
  bool all_double = true;
  for (const auto& t : tensors) {
    if (!t.defined()) throw UsageError("ProcessGroup: undefined tensor in " + what);
    all_double = all_double && t.scalar_type() == torch::kFloat64;
  }
  const auto dtype = all_double ? torch::kFloat64 : torch::kFloat32;
  std::vector<torch::Tensor> flat_parts;
  for (const auto& t : tensors) flat_parts.push_back(t.detach().reshape({-1}).to(backend_->buffer_device, dtype));
  std::vector<torch::Tensor> buffer{torch::cat(flat_parts)};
#ifdef FEWGRASP_HAVE_GLOO
  try {
    c10::intrusive_ptr<c10d::Work> work;
    c10d::AllreduceOptions sum;
    sum.reduceOp = c10d::ReduceOp::SUM;
    sum.timeout = timeout_;
    c10d::BroadcastOptions from;
    from.rootRank = root;
    from.timeout = timeout_;
#ifdef FEWGRASP_HAVE_NCCL
    if (backend_->nccl)
      work = reduce ? backend_->nccl->allreduce(buffer, sum) : backend_->nccl->broadcast(buffer, from);
    else
#endif
      work = reduce ? backend_->gloo->allreduce(buffer, sum) : backend_->gloo->broadcast(buffer, from);
    work->wait(timeout_);
  } catch (const std::exception& x) {
    throw DistributedError("distributed training, rank " + std::to_string(rank_) + " of " + std::to_string(size_) + ": " +
                           (reduce ? "summing the " : "receiving the ") + what +
                           " failed (another worker died or did not answer within " +
                           std::to_string(timeout_.count() / 1000) + " s): " + firstLine(x));
  }
#endif
  std::int64_t offset = 0;
  for (auto& t : tensors) {
    const std::int64_t n = t.numel();
    t.copy_(buffer[0].narrow(0, offset, n).view(t.sizes()));
    offset += n;
  }
  comm_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace fewgrasp::learning
