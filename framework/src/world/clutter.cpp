#include "fewgrasp/world/clutter.h"

namespace fewgrasp::world {

std::string toString(Clutter c) {
  switch (c) {
    case Clutter::NonCluttered: return "N";
    case Clutter::Cluttered: return "C";
    case Clutter::Dense: return "D";
  }
  return "?";
}

bool parseClutter(const std::string& text, Clutter& c) {
  if (text == "N") c = Clutter::NonCluttered;
  else if (text == "C") c = Clutter::Cluttered;
  else if (text == "D") c = Clutter::Dense;
  else return false;
  return true;
}

}  // namespace fewgrasp::world
