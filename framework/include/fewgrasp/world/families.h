#pragma once
/// @file The object families: parametric builders whose instances vary in size, proportion
/// and colour, each with its designated grasping points.
#include <string>
#include <vector>

#include "fewgrasp/core/random.h"
#include "fewgrasp/world/object_model.h"

namespace fewgrasp::world {

/// Which pools may hold a family's objects. "Novel" must mean novel shapes: the held-out
/// families are never in a training task, and the validation families (used to choose
/// models and settings) are not the test families either.
enum class FamilyGroup {
  Seen,              ///< the paper's household families: training and test pools (new instances)
  Assembly,          ///< procedural part assemblies with a random designated part: training only
  HeldOutValidation, ///< shapes no training family has: unseen-family validation only
  HeldOutTest,       ///< shapes no training family has: unseen-family test sets only
};
/// "seen", "assembly", "held_out_validation", "held_out_test".
std::string toString(FamilyGroup group);

/// One family: its name, what makes it hard, and a builder for random instances.
struct Family {
  std::string name;
  std::string difficulty;  ///< one line, e.g. "heavy head: a grasp at the tail slips"
  /// A random instance with the given id; the same Rng state gives the same object.
  ObjectModel (*build)(const std::string& id, Rng& rng);
  FamilyGroup group = FamilyGroup::Seen;
};

/// Every family of every group, in a fixed order (seen first).
const std::vector<Family>& families();
/// The family of a name; throws InputError listing the names if unknown.
const Family& family(const std::string& name);
/// Names of the seen families (the 14 of the training and test pools), in order.
std::vector<std::string> familyNames();
/// Names of the families of one group, in order.
std::vector<std::string> familyNames(FamilyGroup group);

/// Largest box containerBox makes: the scene's other objects must still fit on the table the
/// camera sees (about 0.4 m square), and the locator's search
/// (execution::locateContainerInterior looks 0.20 m across the grasped wall) spans it.
inline constexpr double kMaxContainerInnerLength = 0.20;
inline constexpr double kMaxContainerInnerWidth = 0.14;
inline constexpr double kMaxContainerWallHeight = 0.16;

/// A box of the `box` family whose inside is at least `min_inner_length_m` along its long
/// walls and `min_inner_width_m` between them, with walls at least `min_wall_height_m` high
/// (a bin that takes a second layer of objects): drawn as the family draws (a request the
/// draw already meets gives exactly the family's box for the same Rng state), then
/// lengthened, widened and deepened where needed. For scenes that put several targets into
/// one box. Throws UsageError for a negative request or one beyond the kMaxContainer* sizes.
ObjectModel containerBox(const std::string& id, double min_inner_length_m, double min_inner_width_m, Rng& rng,
                         double min_wall_height_m = 0);

}  // namespace fewgrasp::world
