#pragma once
/// @file Data-parallel training over several processes (PyTorch's c10d): where a worker sits in
/// the run, read from the variables torchrun, Slurm and mpirun users set, and a process group
/// that sums tensors over the workers with timeouts, so a dead worker stops the others.
#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <torch/types.h>

namespace fewgrasp::learning {

/// A collective or the rendezvous failed: another worker died, stopped answering within the
/// timeout, or could not be reached. The message names this rank, the operation and the cause.
class DistributedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Which c10d backend sums the tensors: Gloo (CPU, any tensor through host memory), NCCL (GPU
/// to GPU; only in a build against a CUDA libtorch that has it), or Auto: NCCL when the device
/// is a GPU and NCCL is built in, else Gloo.
enum class CommunicationBackend { Auto, Gloo, Nccl };

/// "auto", "gloo" or "nccl"; throws InputError naming `what` (the option), the value and the choices.
CommunicationBackend parseCommunicationBackend(const std::string& text, const std::string& what);
/// "auto", "gloo", "nccl".
std::string toString(CommunicationBackend backend);

/// Where this process sits in a multi-process run and how it finds the others.
struct DistributedEnvironment {
  int rank = 0;              ///< RANK: 0 .. world_size - 1; rank 0 writes the outputs
  int world_size = 1;        ///< WORLD_SIZE: number of workers (unset: 1, a single process)
  int local_rank = 0;        ///< LOCAL_RANK: index among the workers of this machine (picks its GPU)
  std::string master_addr;   ///< MASTER_ADDR: host of rank 0's TCP store
  int master_port = 0;       ///< MASTER_PORT: its port
  std::string store_file;    ///< FEWGRASP_STORE_FILE: a file store on a shared file system instead of TCP

  bool distributed() const { return world_size > 1; }
  /// Reads RANK, WORLD_SIZE, LOCAL_RANK, MASTER_ADDR, MASTER_PORT and FEWGRASP_STORE_FILE.
  /// Throws InputError naming the variable, its value and what was expected (for example a
  /// WORLD_SIZE of 2 without MASTER_ADDR/MASTER_PORT or FEWGRASP_STORE_FILE).
  static DistributedEnvironment fromEnvironment();
};

/// The workers of one run. Every rank calls the same collectives in the same order; each call
/// waits at most the timeout given to join() and then throws DistributedError instead of
/// hanging. A single process is a group of one whose collectives return at once, so a trainer
/// is written once for both. One thread at a time.
///
/// Backends: Gloo over TCP sums tensors of any device through host memory; NCCL, where built in
/// (FEWGRASP_HAVE_NCCL: a CUDA libtorch with ProcessGroupNCCL), sums them on the GPU.
class ProcessGroup {
 public:
  /// Joins the run with Gloo: rank 0 serves a TCP store at MASTER_ADDR:MASTER_PORT (or all use
  /// the file store), then Gloo connects every pair. Waits at most `timeout` for the others.
  static std::unique_ptr<ProcessGroup> join(const DistributedEnvironment& env, std::chrono::milliseconds timeout);
  /// Joins with the backend chosen for tensors on `device` (see CommunicationBackend). The
  /// choice is checked even in a single process, before any rendezvous: NCCL asked for in a
  /// build without it, or for a CPU device, throws InputError in one line saying what to do.
  static std::unique_ptr<ProcessGroup> join(const DistributedEnvironment& env, std::chrono::milliseconds timeout,
                                            CommunicationBackend backend, const torch::Device& device);
  /// The backend `backend` resolves to for tensors on `device` (Auto decided); throws as join() does.
  static CommunicationBackend resolve(CommunicationBackend backend, const torch::Device& device);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Whether a communication backend built into this program can join more than one process
  /// (false when fewgrasp was configured without Gloo's headers).
  static bool available();
  /// Whether this build has c10d's NCCL backend (a CUDA libtorch with ProcessGroupNCCL).
  static bool ncclAvailable();
  /// The backend chosen at join() (a group of one keeps the choice but never communicates).
  CommunicationBackend backend() const { return backend_kind_; }

  /// Sums every tensor over the ranks, in place. The tensors travel as one flat buffer (one
  /// round trip a call) of float64 when all are float64, else float32; they must be defined
  /// and on one device. `what` names the call in errors ("meta-gradient of step 12").
  void allReduceSum(std::vector<torch::Tensor>& tensors, const std::string& what);
  /// The sum over the ranks of `tensor` as a new tensor that autograd differentiates: the
  /// gradient that reaches it is itself summed over the ranks (each rank holding its part of
  /// one global loss), so a statistic of the whole batch can sit inside a network
  /// (learning/distributed_batch_norm.h). Every rank must run the same backward pass.
  torch::Tensor differentiableSum(const torch::Tensor& tensor, const std::string& what);
  /// Overwrites every rank's tensors with rank `root`'s.
  void broadcast(std::vector<torch::Tensor>& tensors, const std::string& what, int root = 0);
  /// Seconds spent inside collectives so far: the transfer and the wait for slower ranks.
  double communicationSeconds() const { return comm_seconds_; }

 private:
  struct Backend;
  ProcessGroup(int rank, int size, std::unique_ptr<Backend> backend, std::chrono::milliseconds timeout,
               CommunicationBackend kind = CommunicationBackend::Gloo);
  void run(std::vector<torch::Tensor>& tensors, const std::string& what, bool reduce, int root);

  int rank_ = 0, size_ = 1;
  std::unique_ptr<Backend> backend_;
  std::chrono::milliseconds timeout_;
  CommunicationBackend backend_kind_ = CommunicationBackend::Gloo;
  double comm_seconds_ = 0;
};

}  // namespace fewgrasp::learning
