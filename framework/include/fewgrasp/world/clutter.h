#pragma once
/// @file How crowded a scene is (paper §IV-A).
#include <string>

namespace fewgrasp::world {

/// Non-cluttered (N), object-rich or cluttered (C), densely cluttered (D).
enum class Clutter { NonCluttered, Cluttered, Dense };
/// "N", "C", "D".
std::string toString(Clutter clutter);
/// Inverse of toString; false if `text` is none of N, C, D.
bool parseClutter(const std::string& text, Clutter& clutter);

}  // namespace fewgrasp::world
