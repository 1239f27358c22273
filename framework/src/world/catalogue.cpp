#include "fewgrasp/world/catalogue.h"

#include <cstdio>

#include "fewgrasp/core/error.h"
#include "fewgrasp/world/families.h"

namespace fewgrasp::world {

std::string toString(Pool p) { return p == Pool::Train ? "train" : "test"; }

void CatalogueOptions::validate() const {
  if (train_objects < 2)
    throw InputError("catalogue.train_objects = " + std::to_string(train_objects) + "; expected at least 2");
  if (test_objects < 2)
    throw InputError("catalogue.test_objects = " + std::to_string(test_objects) + "; expected at least 2");
  for (const auto& f : families) family(f);  // throws naming the known families
}

Catalogue Catalogue::generate(const CatalogueOptions& options, Rng rng) {
  options.validate();
  const std::vector<std::string> names = options.families.empty() ? familyNames() : options.families;
  Catalogue c;
  std::vector<int> counters(names.size(), 0);
  const std::pair<Pool, int> pools[] = {{Pool::Train, options.train_objects}, {Pool::Test, options.test_objects}};
  std::uint64_t stream = 0;
  for (const auto& [pool, count] : pools) {
    // Deal families round-robin in a shuffled order so every family is in every pool.
    std::vector<std::size_t> order;
    while (int(order.size()) < count) {
      for (auto i : rng.permutation(names.size())) order.push_back(i);
    }
    order.resize(std::size_t(count));
    for (std::size_t fi : order) {
      char id[96];
      std::snprintf(id, sizeof id, "%s_%03d", names[fi].c_str(), counters[fi]++);
      Rng objectRng = rng.fork(1000 + stream++);
      c.entries_.push_back({std::make_shared<const ObjectModel>(family(names[fi]).build(id, objectRng)), pool});
    }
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
