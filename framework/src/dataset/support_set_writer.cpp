#include "fewgrasp/dataset/support_set_writer.h"

#include <set>
#include <sstream>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/core/staged_folder.h"
#include "fewgrasp/dataset/generator.h"
#include "format.h"

namespace fs = std::filesystem;

namespace fewgrasp::dataset {
namespace {

void requirePlain(const std::string& what, const std::string& id) {
  if (!isPlainIdentifier(id))
    throw InputError("support set: " + what + " '" + id +
                     "' is not a plain identifier; expected 1-64 letters, digits, '_', '-' or '.' (not starting with '.')");
}

// objects.yaml for objects known only by id and family (format.cpp's writer takes the
// synthetic world's catalogue, which a recording has none of).
std::string objectsYamlOf(const std::vector<ObjectInfo>& objects) {
  std::ostringstream o;
  o << "format_version: " << kFormatVersion << "\nobjects:\n";
  for (const auto& obj : objects) o << "  - id: " << obj.id << "\n    family: " << obj.family << "\n    pool: " << obj.pool << "\n";
  return o.str();
}

void validate(const SupportDatasetSpec& spec) {
  requirePlain("name", spec.name);
  requirePlain("task id", spec.task_id);
  (void)poolOfSplit(spec.split);
  if (spec.support.empty()) throw InputError("support set '" + spec.name + "': no demonstrated example; expected at least one");
  std::set<std::string> known;
  for (const auto& obj : spec.objects) {
    requirePlain("object id", obj.id);
    requirePlain("family of " + obj.id, obj.family);
    if (!known.insert(obj.id).second) throw InputError("support set: object id '" + obj.id + "' is listed twice");
  }
  std::set<std::string> stems;
  for (const auto& e : spec.support) {
    requirePlain("example stem", e.id);
    if (!stems.insert(e.id).second) throw InputError("support set: example '" + e.id + "' is demonstrated twice");
    std::array<const ObjectLabel*, 2> t{e.target(0), e.target(1)};
    for (int b = 0; b < 2; ++b) {
      if (!t[b]) throw InputError("support set: example '" + e.id + "' has no o" + std::to_string(b + 1) + " (branch " + std::to_string(b) + ")");
      if (t[b]->target_grasps.empty())
        throw InputError("support set: example '" + e.id + "': o" + std::to_string(b + 1) + " has no demonstrated grasp");
    }
    if (t[0]->object_id == t[1]->object_id)
      throw InputError("support set: example '" + e.id + "': o1 and o2 are the same object '" + t[0]->object_id + "'; expected two objects");
    for (const auto& o : e.objects) {
      if (!known.count(o.object_id)) throw InputError("support set: example '" + e.id + "' names object '" + o.object_id + "', which is not in the object list");
      for (const auto& g : o.target_grasps) requirePlain("part of " + o.object_id, g.part);
    }
  }
  for (int b = 0; b < 2; ++b)
    if (spec.support.front().target(b)->object_id != spec.support.back().target(b)->object_id)
      throw InputError("support set: o" + std::to_string(b + 1) + " differs between examples '" + spec.support.front().id + "' and '" +
                       spec.support.back().id + "'; expected the same two objects in every demonstration");
}

}  // namespace

std::string poolOfSplit(const std::string& split) {
  if (split == "train") return "train";
  if (split == "test1" || split == "test2" || split == "noise") return "test";
  if (split == "val_unseen") return "unseen_validation";
  if (split == "test1_unseen" || split == "test2_unseen") return "unseen_test";
  throw UsageError("split '" + split + "' is unknown; expected one of train, test1, test2, noise, val_unseen, test1_unseen, test2_unseen");
}

bool isPlainIdentifier(const std::string& id) {
  if (id.empty() || id.size() > 64 || id[0] == '.') return false;
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

void writeSupportDataset(const SupportDatasetSpec& spec, const fs::path& out) {
  validate(spec);
  StagedFolder staged(out, StagedFolder::Replace::OnlyEmpty);
  const fs::path task_dir = staged.path() / spec.split / spec.task_id;
  fs::create_directories(task_dir);

  std::vector<ObjectInfo> objects = spec.objects;
  for (auto& o : objects) o.pool = poolOfSplit(spec.split);
  writeTextAtomically(staged.path() / detail::kObjectsFile, objectsYamlOf(objects));

  Task task;
  task.id = spec.task_id;
  task.split = spec.split;
  task.clutter = spec.clutter;
  task.target_points = spec.target_points;
  std::set<std::string> distractors;
  std::vector<std::string> stems;
  for (const auto& e : spec.support) {
    for (int b = 0; b < 2; ++b) task.targets[b] = e.target(b)->object_id;
    for (const auto& d : e.distractorIds()) distractors.insert(d);
    writeExample(e, task_dir, e.id);
    stems.push_back(e.id);
  }
  task.support_distractors.assign(distractors.begin(), distractors.end());
  writeTextAtomically(task_dir / detail::kTaskFile, detail::taskYaml(task, stems, {}, {}, {}));

  DatasetInfo info;
  info.name = spec.name;
  info.generator = spec.generator;
  info.camera = spec.camera;
  // Written last, as the generator does: a folder without it is unfinished.
  writeTextAtomically(staged.path() / detail::kDatasetFile, detail::datasetYaml(info, {{spec.split, 1, stems.size()}}));
  staged.commit();
}

}  // namespace fewgrasp::dataset
