#include "fewgrasp/planning/ompl_planners.h"

#include <functional>
#include <map>

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sbl/pSBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include "fewgrasp/core/error.h"

namespace og = ompl::geometric;

namespace fewgrasp::planning {

namespace {

using Allocator = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)>;

template <typename T> Allocator make() {
  return [](const ompl::base::SpaceInformationPtr& si) { return std::make_shared<T>(si); };
}

const std::map<std::string, Allocator>& allocators() {
  // Planners that need a projection (KPIECE family, EST's projected variant, PDST, SBL,
  // STRIDE) use the default projection RealVectorStateSpace registers.
  static const std::map<std::string, Allocator> m = {
      {"ABITstar", make<og::ABITstar>()},   {"AITstar", make<og::AITstar>()},
      {"BFMT", make<og::BFMT>()},           {"BiEST", make<og::BiEST>()},
      {"BiTRRT", make<og::BiTRRT>()},       {"BITstar", make<og::BITstar>()},
      {"BKPIECE1", make<og::BKPIECE1>()},   {"EST", make<og::EST>()},
      {"FMT", make<og::FMT>()},             {"InformedRRTstar", make<og::InformedRRTstar>()},
      {"KPIECE1", make<og::KPIECE1>()},     {"LazyLBTRRT", make<og::LazyLBTRRT>()},
      {"LazyPRM", make<og::LazyPRM>()},     {"LazyPRMstar", make<og::LazyPRMstar>()},
      {"LazyRRT", make<og::LazyRRT>()},     {"LBKPIECE1", make<og::LBKPIECE1>()},
      {"LBTRRT", make<og::LBTRRT>()},       {"PDST", make<og::PDST>()},
      {"PRM", make<og::PRM>()},             {"PRMstar", make<og::PRMstar>()},
      {"ProjEST", make<og::ProjEST>()},     {"pRRT", make<og::pRRT>()},
      {"pSBL", make<og::pSBL>()},           {"RRT", make<og::RRT>()},
      {"RRTConnect", make<og::RRTConnect>()}, {"RRTsharp", make<og::RRTsharp>()},
      {"RRTstar", make<og::RRTstar>()},     {"RRTXstatic", make<og::RRTXstatic>()},
      {"SBL", make<og::SBL>()},             {"SORRTstar", make<og::SORRTstar>()},
      {"SPARS", make<og::SPARS>()},         {"SPARStwo", make<og::SPARStwo>()},
      {"SST", make<og::SST>()},             {"STRIDE", make<og::STRIDE>()},
      {"TRRT", make<og::TRRT>()},
  };
  return m;
}

}  // namespace

const std::vector<std::string>& geometricPlannerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& kv : allocators()) n.push_back(kv.first);
    return n;
  }();
  return names;
}

void checkPlannerName(const std::string& name) {
  if (allocators().count(name)) return;
  std::string all;
  for (const auto& n : geometricPlannerNames()) all += (all.empty() ? "" : ", ") + n;
  throw InputError("OMPL planner '" + name + "' is unknown; expected one of: " + all);
}

ompl::base::PlannerPtr allocateGeometricPlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si) {
  checkPlannerName(name);
  return allocators().at(name)(si);
}

}  // namespace fewgrasp::planning
