#pragma once
/// @file Indiscriminate grasping on single-object scenes rendered from a dataset's world.
///
/// One object of the chosen pool lies alone on the table at a random pose; a method's single
/// best grasp is right when it matches any designated grasp of the object by the paper's grid
/// metric (position and width within 2 cells of width/28 px, rotation within 24 degrees).
/// This is the setting of the paper's indiscriminate experiment (§IV-D) and of GR-ConvNet.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "fewgrasp/core/grasp.h"
#include "fewgrasp/core/rgbd_image.h"

namespace fewgrasp::evaluation {

/// One rendered single-object scene with every designated grasp of its object.
struct SingleObjectScene {
  std::string object_id, family;
  RgbdImage image;
  std::vector<PlanarGrasp> grasps;
};

/// `count` scenes from the world that generated `dataset_dir` (its generation.yaml), each
/// with one object of `pool` ("train" or "test") cycling through the pool's objects in a
/// seeded order, placed at a seeded random pose. Same arguments, same scenes. Throws
/// InputError naming the file if the dataset has no generation.yaml.
std::vector<SingleObjectScene> makeSingleObjectScenes(const std::filesystem::path& dataset_dir, int count,
                                                      std::uint64_t seed, const std::string& pool = "test");

}  // namespace fewgrasp::evaluation
