#include "fewgrasp/learning/provenance.h"

#include <cstdint>
#include <cstdio>

#include "fewgrasp/core/atomic_file.h"

namespace fewgrasp::learning {

std::string fingerprint(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string sourceCommit(const std::filesystem::path& folder) {
  const std::string cmd = "git -C '" + (folder.empty() ? std::string(".") : folder.string()) +
                          "' rev-parse --short HEAD 2>/dev/null";
  std::string out;
  if (FILE* f = popen(cmd.c_str(), "r")) {
    char buf[64];
    while (fgets(buf, sizeof buf, f)) out += buf;
    pclose(f);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

std::map<std::string, std::string> trainingProvenance(const TrainingRequest& request, const dataset::Dataset& ds) {
  return {{"config_file", request.config_file.string()},
          {"config", request.config_text},
          {"seed", std::to_string(request.seed)},
          {"dataset", ds.root().string()},
          {"dataset_name", ds.info().name},
          {"dataset_seed", std::to_string(ds.info().seed)},
          {"dataset_hash", fingerprint(readTextFile(ds.root() / "dataset.yaml") + readTextFile(ds.root() / "objects.yaml"))},
          {"commit", sourceCommit(request.config_file.parent_path())}};
}

}  // namespace fewgrasp::learning
