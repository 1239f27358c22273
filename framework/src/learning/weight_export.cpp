#include "fewgrasp/learning/weight_export.h"

#include <fstream>
#include <iterator>

#include <torch/serialize.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"

namespace fewgrasp::learning {

ExportedWeights exportableWeights(const Checkpoint& checkpoint) {
  ExportedWeights w;
  w.metadata = checkpoint.metadata;
  for (const auto& [name, t] : checkpoint.tensors)
    if (name.rfind("adam.", 0) != 0 && name.rfind("average.", 0) != 0)
      w.tensors.emplace_back(name, t.detach().to(torch::kCPU).contiguous());
  return w;
}

void writeExportedWeights(const std::filesystem::path& path, const ExportedWeights& weights) {
  c10::Dict<std::string, std::string> metadata;
  for (const auto& [k, v] : weights.metadata) metadata.insert(k, v);
  c10::Dict<std::string, at::Tensor> tensors;
  c10::List<std::string> names;
  for (const auto& [name, t] : weights.tensors) {
    tensors.insert(name, t.detach().to(torch::kCPU).contiguous());
    names.push_back(name);
  }
  c10::impl::GenericDict root(c10::StringType::get(), c10::AnyType::get());
  root.insert(std::string("format"), std::string(kWeightExportFormat));
  root.insert(std::string("metadata"), metadata);
  root.insert(std::string("names"), names);
  root.insert(std::string("tensors"), tensors);
  const std::vector<char> bytes = torch::pickle_save(c10::IValue(root));
  writeFileAtomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out) throw InputError(tmp.string() + ": cannot write the exported weights");
  });
}

ExportedWeights readExportedWeights(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read exported weights (no such file?)");
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  c10::IValue root;
  try {
    root = torch::pickle_load(bytes);
  } catch (const c10::Error& e) {
    throw InputError(path.string() + ": not a torch.save file (" + std::string(e.what_without_backtrace()).substr(0, 120) + ")");
  }
  if (!root.isGenericDict()) throw InputError(path.string() + ": not fewgrasp exported weights (no dict at the top)");
  const auto dict = root.toGenericDict();
  if (!dict.contains("format") || dict.at("format").toStringRef() != kWeightExportFormat)
    throw InputError(path.string() + ": not fewgrasp exported weights (expected format '" +
                     std::string(kWeightExportFormat) + "')");
  ExportedWeights w;
  for (const auto& e : dict.at("metadata").toGenericDict()) w.metadata[e.key().toStringRef()] = e.value().toStringRef();
  const auto tensors = dict.at("tensors").toGenericDict();
  for (const c10::IValue& n : dict.at("names").toListRef())
    w.tensors.emplace_back(n.toStringRef(), tensors.at(n).toTensor());
  return w;
}

}  // namespace fewgrasp::learning
