#include "fewgrasp/world/catalogue.h"

#include <cstdio>

#include "fewgrasp/core/error.h"
#include "fewgrasp/world/families.h"

namespace fewgrasp::world {

std::string toString(Pool p) {
  switch (p) {
    case Pool::Train: return "train";
    case Pool::Test: return "test";
    case Pool::UnseenValidation: return "unseen_validation";
    case Pool::UnseenTest: return "unseen_test";
  }
  return "?";
}

Pool poolFromString(const std::string& name) {
  for (Pool p : {Pool::Train, Pool::Test, Pool::UnseenValidation, Pool::UnseenTest})
    if (toString(p) == name) return p;
  throw InputError("pool '" + name + "': expected train, test, unseen_validation or unseen_test");
}

void CatalogueOptions::validate() const {
  if (train_objects < 2)
    throw InputError("catalogue.train_objects = " + std::to_string(train_objects) + "; expected at least 2");
  if (test_objects < 2)
    throw InputError("catalogue.test_objects = " + std::to_string(test_objects) + "; expected at least 2");
  for (const auto& [key, n] : {std::pair<const char*, int>{"assembly_objects", assembly_objects},
                                {"unseen_validation_objects", unseen_validation_objects},
                                {"unseen_test_objects", unseen_test_objects}})
    if (n < 0) throw InputError(std::string("catalogue.") + key + " = " + std::to_string(n) + "; expected at least 0");
  for (const auto& f : families)
    if (family(f).group != FamilyGroup::Seen)  // family() throws naming the known families
      throw InputError("catalogue.families: '" + f + "' is a " + toString(family(f).group) +
                       " family; expected a seen family (the held-out and assembly families have pools of their own)");
}

namespace {

// Appends `count` objects of `names`, dealt round-robin in shuffled rounds, to `entries`.
void deal(std::vector<CatalogueEntry>& entries, const std::vector<std::string>& names, Pool pool, int count, Rng& rng,
          std::vector<int>& counters, std::uint64_t& stream) {
  std::vector<std::size_t> order;
  while (int(order.size()) < count)
    for (auto i : rng.permutation(names.size())) order.push_back(i);
  order.resize(std::size_t(count));
  for (std::size_t fi : order) {
    char id[96];
    std::snprintf(id, sizeof id, "%s_%03d", names[fi].c_str(), counters[fi]++);
    Rng objectRng = rng.fork(1000 + stream++);
    entries.push_back({std::make_shared<const ObjectModel>(family(names[fi]).build(id, objectRng)), pool});
  }
}

}  // namespace

Catalogue Catalogue::generate(const CatalogueOptions& options, Rng rng) {
  options.validate();
  const std::vector<std::string> names = options.families.empty() ? familyNames() : options.families;
  Catalogue c;
  std::vector<int> counters(names.size(), 0);
  std::uint64_t stream = 0;
  // Seen families: every family in both pools (the layout of the paper's Table I).
  deal(c.entries_, names, Pool::Train, options.train_objects, rng, counters, stream);
  deal(c.entries_, names, Pool::Test, options.test_objects, rng, counters, stream);
  // The other groups draw from a stream of their own, so the seen objects stay as they were.
  Rng more = rng.fork(2);
  std::uint64_t moreStream = 0;
  const std::pair<FamilyGroup, std::pair<Pool, int>> groups[] = {
      {FamilyGroup::Assembly, {Pool::Train, options.assembly_objects}},
      {FamilyGroup::HeldOutValidation, {Pool::UnseenValidation, options.unseen_validation_objects}},
      {FamilyGroup::HeldOutTest, {Pool::UnseenTest, options.unseen_test_objects}}};
  for (const auto& [group, poolCount] : groups) {
    const std::vector<std::string> groupNames = familyNames(group);
    std::vector<int> groupCounters(groupNames.size(), 0);
    deal(c.entries_, groupNames, poolCount.first, poolCount.second, more, groupCounters, moreStream);
  }
  return c;
}

std::vector<std::size_t> Catalogue::pool(Pool p) const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].pool == p) out.push_back(i);
  return out;
}

std::size_t Catalogue::indexOf(const std::string& id) const {
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].model->id == id) return i;
  throw UsageError("catalogue has no object '" + id + "'");
}

}  // namespace fewgrasp::world
