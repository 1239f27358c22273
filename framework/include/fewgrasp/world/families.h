#pragma once
/// @file The object families: parametric builders whose instances vary in size, proportion
/// and colour, each with its designated grasping points.
#include <string>
#include <vector>

#include "fewgrasp/core/random.h"
#include "fewgrasp/world/object_model.h"

namespace fewgrasp::world {

/// One family: its name, what makes it hard, and a builder for random instances.
struct Family {
  std::string name;
  std::string difficulty;  ///< one line, e.g. "heavy head: a grasp at the tail slips"
  /// A random instance with the given id; the same Rng state gives the same object.
  ObjectModel (*build)(const std::string& id, Rng& rng);
};

/// Every family, in a fixed order.
const std::vector<Family>& families();
/// The family of a name; throws InputError listing the names if unknown.
const Family& family(const std::string& name);
/// Names of every family, in order.
std::vector<std::string> familyNames();

}  // namespace fewgrasp::world
