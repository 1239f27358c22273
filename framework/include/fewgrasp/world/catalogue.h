#pragma once
/// @file The set of object instances a dataset or world draws from, split into pools.
#include <memory>
#include <string>
#include <vector>

#include "fewgrasp/core/random.h"
#include "fewgrasp/world/object_model.h"

namespace fewgrasp::world {

/// Which tasks may use an object (each object is in exactly one pool): training tasks, test
/// tasks of the seen families (new instances), or the unseen-family splits, whose families no
/// training task uses, with validation families kept apart from test families.
enum class Pool { Train, Test, UnseenValidation, UnseenTest };
/// "train", "test", "unseen_validation", "unseen_test".
std::string toString(Pool pool);
/// The pool of a name; throws InputError listing the names if unknown.
Pool poolFromString(const std::string& name);

/// One catalogued object.
struct CatalogueEntry {
  std::shared_ptr<const ObjectModel> model;  ///< shared with the scenes that hold it
  Pool pool = Pool::Train;
};

/// How many objects of which families to make.
struct CatalogueOptions {
  int train_objects = 122;            ///< seen-family objects of the train pool
  int test_objects = 47;              ///< seen-family objects of the test pool
  std::vector<std::string> families;  ///< seen families to draw from; empty = all seen families
  int assembly_objects = 60;          ///< procedural assemblies, added to the train pool
  int unseen_validation_objects = 16; ///< objects of the held-out validation families
  int unseen_test_objects = 48;       ///< objects of the held-out test families
  /// Throws InputError naming the option if the seen counts are below 2, another count is
  /// negative, or a family is unknown or not a seen family.
  void validate() const;
};

/// Object instances: the seen families' train then test pool, then the assemblies (train
/// pool), then the unseen validation and unseen test pools. Families are dealt round-robin
/// (shuffled), so each pool covers every family of its group when it has at least as many
/// objects as the group has families. The seen objects do not depend on the other counts.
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
