#include "fewgrasp/learning/checkpoint.h"

#include <cinttypes>
#include <cstdio>
#include <sstream>

#include <spdlog/spdlog.h>
#include <torch/serialize.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"

namespace fewgrasp::learning {
namespace {

// Archive keys may not contain '.', so tensors are stored by index and their names as a list.
constexpr const char* kMagicKey = "fewgrasp_checkpoint";
constexpr std::int64_t kFormat = 1;

std::string shapeOf(const torch::Tensor& t) {
  std::ostringstream s;
  s << "[";
  for (int64_t i = 0; i < t.dim(); ++i) s << (i ? ", " : "") << t.size(i);
  s << "]";
  return s.str();
}

c10::List<std::string> toList(const std::vector<std::string>& v) {
  c10::List<std::string> l;
  for (const auto& s : v) l.push_back(s);
  return l;
}

std::vector<std::string> fromList(const c10::IValue& v) {
  std::vector<std::string> out;
  for (const c10::IValue& e : v.toListRef()) out.push_back(e.toStringRef());
  return out;
}

// The archive entry holding the content checksum. Files written before it existed (the
// shipped models among them) have none and load as legacy files: their weights are still
// checked for NaN and infinity, but a damaged byte cannot be told from a trained one.
constexpr const char* kChecksumKey = "content_checksum";

/// FNV-1a (64 bit) over every tensor's name, dtype, shape and bytes and every metadata
/// entry, in file order: a flipped bit anywhere in the weights or the metadata changes it.
class ContentHash {
 public:
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ULL;
  }
  void add(const std::string& s) {
    const std::uint64_t n = s.size();
    add(&n, sizeof n);
    add(s.data(), s.size());
  }
  void add(const torch::Tensor& tensor) {
    const torch::Tensor t = tensor.detach().cpu().contiguous();
    add(std::string(c10::toString(t.scalar_type())));
    for (std::int64_t d : t.sizes()) add(&d, sizeof d);
    add(t.data_ptr(), std::size_t(t.numel()) * t.element_size());
  }
  std::string text() const {
    char buf[32];
    std::snprintf(buf, sizeof buf, "fnv1a64:%016" PRIx64, h_);
    return buf;
  }

 private:
  std::uint64_t h_ = 1469598103934665603ULL;
};

std::string contentChecksum(const Checkpoint& c) {
  ContentHash h;
  for (const auto& [name, t] : c.tensors) {
    h.add(name);
    h.add(t);
  }
  for (const auto& [k, v] : c.metadata) {
    h.add(k);
    h.add(v);
  }
  return h.text();
}

/// Throws InputError naming the file and the first tensor holding NaN or infinity: weights
/// like these give maps of NaN, which every threshold reads as "no grasp", and a run that
/// exits 0 with nothing lifted.
void requireFinite(const Checkpoint& c, const std::filesystem::path& path) {
  for (const auto& [name, t] : c.tensors) {
    if (!t.is_floating_point()) continue;
    const std::int64_t bad = (~torch::isfinite(t)).sum().item<std::int64_t>();
    if (bad > 0)
      throw InputError(path.string() + ": tensor '" + name + "' holds " + std::to_string(bad) + " NaN or infinite value" +
                       (bad == 1 ? "" : "s") + " of " + std::to_string(t.numel()) +
                       "; the training that wrote it diverged, or the file is damaged");
  }
}

}  // namespace

const torch::Tensor& Checkpoint::tensor(const std::string& name, const std::filesystem::path& file) const {
  for (const auto& [n, t] : tensors)
    if (n == name) return t;
  throw InputError((file.empty() ? std::string("checkpoint") : file.string()) + ": no tensor '" + name + "'");
}

bool Checkpoint::has(const std::string& name) const {
  for (const auto& [n, t] : tensors)
    if (n == name) return true;
  return false;
}

std::string Checkpoint::meta(const std::string& key, const std::string& fallback) const {
  auto it = metadata.find(key);
  return it == metadata.end() ? fallback : it->second;
}

void saveCheckpoint(const std::filesystem::path& path, const Checkpoint& checkpoint) {
  torch::serialize::OutputArchive archive;
  archive.write(kMagicKey, c10::IValue(kFormat));
  std::vector<std::string> names, keys, values;
  for (std::size_t i = 0; i < checkpoint.tensors.size(); ++i) {
    names.push_back(checkpoint.tensors[i].first);
    // Always as CPU tensors, so that a checkpoint written on a GPU loads on a machine without one.
    archive.write("t" + std::to_string(i), checkpoint.tensors[i].second.detach().to(torch::kCPU).contiguous());
  }
  for (const auto& [k, v] : checkpoint.metadata) {
    keys.push_back(k);
    values.push_back(v);
  }
  archive.write("tensor_names", c10::IValue(toList(names)));
  archive.write("meta_keys", c10::IValue(toList(keys)));
  archive.write("meta_values", c10::IValue(toList(values)));
  archive.write(kChecksumKey, c10::IValue(contentChecksum(checkpoint)));
  writeFileAtomically(path, [&](const std::filesystem::path& tmp) { archive.save_to(tmp.string()); });
}

Checkpoint loadCheckpoint(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw InputError(path.string() + ": checkpoint file does not exist");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path.string(), torch::Device(torch::kCPU));  // map_location: CPU
  } catch (const c10::Error& e) {
    throw InputError(path.string() + ": not a readable torch archive (" +
                     std::string(e.what_without_backtrace()).substr(0, 120) + ")");
  } catch (const std::exception& e) {
    throw InputError(path.string() + ": not a readable torch archive (" + std::string(e.what()).substr(0, 120) + ")");
  }
  c10::IValue magic;
  bool has_magic = false;
  try {
    has_magic = archive.try_read(kMagicKey, magic);
  } catch (const std::exception& e) {
    throw InputError(path.string() + ": damaged checkpoint (" + std::string(e.what()).substr(0, 160) + ")");
  }
  if (!has_magic || !magic.isInt())
    throw InputError(path.string() + ": not a fewgrasp checkpoint (no '" + std::string(kMagicKey) + "' entry)");
  if (magic.toInt() != kFormat)
    throw InputError(path.string() + ": checkpoint format " + std::to_string(magic.toInt()) + ", expected " +
                     std::to_string(kFormat));
  Checkpoint c;
  c10::IValue stored_checksum;
  try {
    c10::IValue names, keys, values;
    archive.read("tensor_names", names);
    archive.read("meta_keys", keys);
    archive.read("meta_values", values);
    const auto n = fromList(names), k = fromList(keys), v = fromList(values);
    if (k.size() != v.size()) throw InputError(path.string() + ": corrupt metadata (keys and values differ in number)");
    for (std::size_t i = 0; i < k.size(); ++i) c.metadata[k[i]] = v[i];
    for (std::size_t i = 0; i < n.size(); ++i) {
      torch::Tensor t;
      archive.read("t" + std::to_string(i), t);
      c.tensors.emplace_back(n[i], t);
    }
    archive.try_read(kChecksumKey, stored_checksum);
  } catch (const InputError&) {
    throw;
  } catch (const c10::Error& e) {
    // A damaged archive fails inside torch with a message that does not say which file.
    throw InputError(path.string() + ": damaged checkpoint (" +
                     std::string(e.what_without_backtrace()).substr(0, 160) + ")");
  } catch (const std::exception& e) {
    // Some of torch's errors (a missing archive entry) are not c10::Error.
    throw InputError(path.string() + ": damaged checkpoint (" + std::string(e.what()).substr(0, 160) + ")");
  }
  if (stored_checksum.isString()) {
    const std::string want = stored_checksum.toStringRef(), got = contentChecksum(c);
    if (want != got)
      throw InputError(path.string() + ": checkpoint content does not match its checksum (stored " + want +
                       ", computed " + got + "); the file is damaged");
  } else if (!stored_checksum.isNone()) {
    throw InputError(path.string() + ": damaged checkpoint ('" + kChecksumKey + "' is not a string)");
  } else {
    spdlog::debug("{}: legacy checkpoint without a content checksum; weights checked for NaN/inf only", path.string());
  }
  requireFinite(c, path);
  return c;
}

bool hasContentChecksum(const std::filesystem::path& path) {
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path.string());
  } catch (const c10::Error&) {
    return false;
  }
  c10::IValue v;
  return archive.try_read(kChecksumKey, v) && v.isString();
}

void requireMetadata(const Checkpoint& checkpoint, const std::filesystem::path& file,
                     const std::map<std::string, std::string>& expected) {
  std::string problems;
  for (const auto& [key, want] : expected) {
    auto it = checkpoint.metadata.find(key);
    if (it == checkpoint.metadata.end())
      problems += (problems.empty() ? "" : "; ") + ("checkpoint has no '" + key + "' (configuration asks for '" + want + "')");
    else if (it->second != want)
      problems += (problems.empty() ? "" : "; ") + ("checkpoint has " + key + " = '" + it->second +
                                                    "' but the configuration asks for '" + want + "'");
  }
  if (!problems.empty()) throw InputError(file.string() + ": " + problems);
}

void copyTensorsInto(const Checkpoint& checkpoint, const std::filesystem::path& file, NamedTensors& into,
                     const std::vector<std::string>& ignore_prefixes) {
  auto ignored = [&](const std::string& name) {
    for (const auto& p : ignore_prefixes)
      if (name.rfind(p, 0) == 0) return true;
    return false;
  };
  std::string missing, unexpected;
  for (auto& [name, target] : into) {
    if (!checkpoint.has(name)) {
      missing += (missing.empty() ? "" : ", ") + name;
      continue;
    }
    const torch::Tensor& src = checkpoint.tensor(name, file);
    if (!src.sizes().equals(target.sizes()))
      throw InputError(file.string() + ": tensor '" + name + "' has shape " + shapeOf(src) +
                       " but the configured network expects " + shapeOf(target) +
                       " (was it trained with another configuration?)");
  }
  for (const auto& [name, t] : checkpoint.tensors) {
    if (ignored(name)) continue;
    bool found = false;
    for (const auto& [n, x] : into) found = found || n == name;
    if (!found) unexpected += (unexpected.empty() ? "" : ", ") + name;
  }
  if (!missing.empty() || !unexpected.empty())
    throw InputError(file.string() + ": checkpoint does not fit the configured network" +
                     (missing.empty() ? "" : "; missing tensors: " + missing) +
                     (unexpected.empty() ? "" : "; unexpected tensors: " + unexpected));
  torch::NoGradGuard guard;
  for (auto& [name, target] : into) target.copy_(checkpoint.tensor(name, file));
}

}  // namespace fewgrasp::learning
