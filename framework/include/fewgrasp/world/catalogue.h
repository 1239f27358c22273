#pragma once
/// @file The set of object instances a dataset or world draws from, split into pools.
#include <memory>
#include <string>
#include <vector>

#include "fewgrasp/core/random.h"
#include "fewgrasp/world/object_model.h"

namespace fewgrasp::world {

/// Which tasks may use an object: training tasks or test tasks (never both).
enum class Pool { Train, Test };
/// "train", "test".
std::string toString(Pool pool);

/// One catalogued object.
struct CatalogueEntry {
  std::shared_ptr<const ObjectModel> model;  ///< shared with the scenes that hold it
  Pool pool = Pool::Train;
};

/// How many objects of which families to make.
struct CatalogueOptions {
  int train_objects = 122;
  int test_objects = 47;
  std::vector<std::string> families;  ///< empty = every family
  /// Throws InputError naming the option if counts are below 2 or a family is unknown.
  void validate() const;
};

/// Object instances, the train pool first. Families are dealt round-robin (shuffled), so
/// each pool covers every family when it has at least as many objects as there are families.
class Catalogue {
 public:
  static Catalogue generate(const CatalogueOptions& options, Rng rng);
  const std::vector<CatalogueEntry>& entries() const { return entries_; }
  const CatalogueEntry& at(std::size_t i) const { return entries_.at(i); }
  std::size_t size() const { return entries_.size(); }
  /// Indices of the objects of a pool, in order.
  std::vector<std::size_t> pool(Pool pool) const;
  /// Index of an object id; throws UsageError if absent.
  std::size_t indexOf(const std::string& id) const;

 private:
  std::vector<CatalogueEntry> entries_;
};

}  // namespace fewgrasp::world
