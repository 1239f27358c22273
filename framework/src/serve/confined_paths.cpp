#include "fewgrasp/serve/confined_paths.h"

#include "fewgrasp/core/error.h"

namespace fs = std::filesystem;

namespace fewgrasp::serve {
namespace {

// The lexical rules every browser-given path obeys before the file system is asked anything.
fs::path checkedRelative(const std::string& relative) {
  if (relative.find('\0') != std::string::npos) throw InputError("path refused: it holds a NUL character");
  const fs::path p(relative);
  if (p.is_absolute() || (!relative.empty() && relative[0] == '/'))
    throw InputError("path '" + relative + "' refused: absolute; expected a path relative to one of the served folders");
  for (const auto& part : p)
    if (part == "..") throw InputError("path '" + relative + "' refused: '..' leaves the served folder");
  return p.lexically_normal();
}

fs::path canonicalFolder(const fs::path& dir, const char* what) {
  std::error_code ec;
  const fs::path c = fs::canonical(dir, ec);
  if (ec || !fs::is_directory(c, ec))
    throw InputError(std::string(what) + " '" + dir.string() + "' does not exist or is not a folder");
  return c;
}

}  // namespace

ConfinedPaths::ConfinedPaths(const std::vector<fs::path>& read_roots, const fs::path& write_root) {
  for (const auto& r : read_roots) read_roots_.push_back(canonicalFolder(r, "data folder"));
  std::error_code ec;
  fs::create_directories(write_root, ec);
  write_root_ = canonicalFolder(write_root, "output folder");
  read_roots_.push_back(write_root_);
}

bool ConfinedPaths::isInside(const fs::path& path, const fs::path& root) {
  auto r = root.begin(), p = path.begin();
  for (; r != root.end(); ++r, ++p)
    if (p == path.end() || *p != *r) return false;
  return true;
}

fs::path ConfinedPaths::resolveForReading(std::size_t root, const std::string& relative) const {
  if (root >= read_roots_.size())
    throw InputError("folder index " + std::to_string(root) + " refused; expected 0.." + std::to_string(read_roots_.size() - 1));
  const fs::path rel = checkedRelative(relative);
  std::error_code ec;
  const fs::path full = fs::canonical(read_roots_[root] / rel, ec);  // follows every symlink
  if (ec) throw InputError("path '" + relative + "' not found in " + read_roots_[root].string());
  if (!isInside(full, read_roots_[root]))
    throw InputError("path '" + relative + "' refused: it leads to " + full.string() + ", outside the served folder " +
                     read_roots_[root].string() + " (a symlink?)");
  return full;
}

fs::path ConfinedPaths::resolveForWriting(const std::string& relative) const {
  const fs::path rel = checkedRelative(relative);
  if (rel.empty() || rel == ".") throw InputError("path '" + relative + "' refused: names the output folder itself");
  const fs::path full = write_root_ / rel;
  std::error_code ec;
  if (fs::is_symlink(full, ec)) throw InputError("path '" + relative + "' refused: it is a symlink in the output folder");
  // The deepest existing ancestor decides where the write would land.
  fs::path existing = full.parent_path();
  while (!fs::exists(existing, ec) && existing != write_root_) existing = existing.parent_path();
  const fs::path anchor = fs::canonical(existing, ec);
  if (ec || !isInside(anchor, write_root_))
    throw InputError("path '" + relative + "' refused: it leads outside the output folder " + write_root_.string() + " (a symlink?)");
  return full;
}

}  // namespace fewgrasp::serve
