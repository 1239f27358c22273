#include "strict_yaml.h"

#include <map>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

namespace fewgrasp {
namespace {

/// Tags a reader may meet: none ("?" for plain and "!" for quoted scalars, as yaml-cpp reports
/// them) and the core schema's (!!str, !!int, ...); the readers check every value's type.
bool knownTag(const std::string& tag) {
  static const std::string kCore = "tag:yaml.org,2002:";
  if (tag.empty() || tag == "?" || tag == "!") return true;
  if (tag.rfind(kCore, 0) != 0) return false;
  const std::string t = tag.substr(kCore.size());
  return t == "str" || t == "int" || t == "float" || t == "bool" || t == "null" || t == "map" || t == "seq";
}

std::string shownTag(const std::string& tag) {
  static const std::string kCore = "tag:yaml.org,2002:";
  return tag.rfind(kCore, 0) == 0 ? "!!" + tag.substr(kCore.size()) : tag;
}

class StrictnessHandler : public YAML::EventHandler {
 public:
  StrictnessHandler(const std::filesystem::path& file, std::vector<Diagnostic>& out) : file_(file), out_(out) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, "", nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, "", nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t, const std::string& value) override {
    node(mark, tag, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t, YAML::EmitterStyle::value) override {
    const std::string path = node(mark, tag, nullptr);
    frames_.push_back({false, true, path, 0, {}, {}});
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t, YAML::EmitterStyle::value) override {
    const std::string path = node(mark, tag, nullptr);
    frames_.push_back({true, true, path, 0, {}, {}});
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    bool is_map;
    bool expect_key;   // maps: the next node is a key
    std::string path;  // key path of this collection
    std::size_t index; // sequences: index of the next item
    std::map<std::string, int> key_lines;  // maps: each scalar key and its line
    std::string current_key;               // maps: key path of the value that follows
  };

  void problem(const YAML::Mark& mark, const std::string& key, const std::string& message) {
    Diagnostic d;
    d.file = file_;
    d.line = mark.is_null() ? 0 : mark.line + 1;
    d.column = mark.is_null() ? 0 : mark.column + 1;
    d.key = key;
    d.message = message;
    out_.push_back(std::move(d));
  }

  // A node begins: checks its tag and, for a map key, that the key is new. Returns the key
  // path of the node (for the collections it opens).
  std::string node(const YAML::Mark& mark, const std::string& tag, const std::string* scalar) {
    std::string path;
    if (!frames_.empty()) {
      Frame& f = frames_.back();
      if (f.is_map && f.expect_key) {
        f.expect_key = false;
        if (scalar) {
          path = f.path.empty() ? *scalar : f.path + "." + *scalar;
          f.current_key = path;
          const int line = mark.line + 1;
          auto [it, inserted] = f.key_lines.emplace(*scalar, line);
          if (!inserted)
            problem(mark, path, "duplicate key '" + *scalar + "' (first at line " + std::to_string(it->second) +
                                    "); a key may appear only once in a map");
        }
        if (!knownTag(tag)) problem(mark, path, "unknown tag '" + shownTag(tag) + "' on a key; expected no tag");
        return path;
      }
      if (f.is_map) {
        f.expect_key = true;
        path = f.current_key;
      } else {
        path = f.path + "[" + std::to_string(f.index++) + "]";
      }
    }
    if (!knownTag(tag))
      problem(mark, path, "unknown tag '" + shownTag(tag) + "'; expected no tag (or a core one such as !!str)");
    return path;
  }

  const std::filesystem::path& file_;
  std::vector<Diagnostic>& out_;
  std::vector<Frame> frames_;
};

/// Counts documents and marks where the second one starts.
class DocumentCounter : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  YAML::Mark start = YAML::Mark::null_mark();
};

}  // namespace

std::vector<Diagnostic> strictnessProblems(const std::string& text, const std::filesystem::path& file) {
  std::vector<Diagnostic> out;
  std::istringstream in(text);
  YAML::Parser parser(in);
  StrictnessHandler first(file, out);
  if (!parser.HandleNextDocument(first)) return out;
  DocumentCounter rest;
  if (parser.HandleNextDocument(rest)) {
    Diagnostic d;
    d.file = file;
    d.line = rest.start.is_null() ? 0 : rest.start.line + 1;
    d.column = rest.start.is_null() ? 0 : rest.start.column + 1;
    d.message = "a second YAML document; a fewgrasp file holds exactly one (remove the '---' and what follows, "
                "or merge it into the first)";
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace fewgrasp
