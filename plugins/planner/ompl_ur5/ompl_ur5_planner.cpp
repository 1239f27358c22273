#include "ompl_ur5_planner.h"

#include <cmath>

#include "fewgrasp/core/error.h"
#include "fewgrasp/planning/ompl_planners.h"

namespace fewgrasp::ompl_ur5 {

plugin::ParamSchema OmplUr5Planner::schema() {
  const planning::PlannerSettings d;
  plugin::ParamSchema s;
  s.path("robot", robot::RobotConfig::defaultUr5File().string(), "robot YAML (URDF, limits, camera, table, bin)");
  s.text("planner", d.planner, "OMPL geometric planner (class name); set explicitly, OMPL's default here is LBKPIECE1")
      .oneOf(planning::geometricPlannerNames());
  s.number("timeout", d.timeout, "seconds per joint-space leg").range(1e-3, 600);
  s.number("validity_resolution", d.validity_resolution,
           "OMPL state validity checking resolution (fraction of the joint space extent)").range(1e-6, 1);
  s.flag("simplify", d.simplify, "simplifySolution after each solve");
  s.number("simplify_time", d.simplify_time, "seconds allowed for simplification").range(0, 10);
  s.integer("max_attempts", d.max_attempts, "re-plans (resolution / 4 each) when the dense check rejects a path").range(1, 10);
  s.number("approach_height", d.approach_height, "pre-grasp height above the grasp point (m)").range(0.01, 0.5);
  s.number("lift_height", d.lift_height, "lift after closing (m)").range(0.01, 0.5);
  s.number("place_height", d.place_height, "release height above the bin rim (m)").range(0, 0.5);
  s.number("opening_margin", d.opening_margin, "open this much wider than the grasp width (m)").range(0, 0.085);
  s.number("cartesian_step", d.cartesian_step, "TCP step of straight-line legs (m)").range(1e-4, 0.05);
  s.number("max_joint_jump", d.max_joint_jump, "largest joint change per Cartesian step (rad)").range(1e-3, 1);
  s.number("close_time", d.close_time, "seconds to close or open the gripper").range(0.01, 10);
  s.number("dense_joint_step_deg", d.dense_joint_step * 180.0 / M_PI, "final dense check: joint step (deg)").range(0.01, 10);
  s.number("dense_tcp_step", d.dense_tcp_step, "final dense check: TCP step (m)").range(1e-4, 0.1);
  s.number("padding", d.padding, "robot collision shapes inflated by this (m)").range(0, 0.1);
  s.number("heightmap_cell", d.heightmap.cell, "heightmap cell side for scene obstacles from depth (m)").range(0.001, 0.1);
  s.number("heightmap_min_height", d.heightmap.min_height, "points lower than this above the table are table (m)").range(0, 0.1);
  return s;
}

planning::PlannerSettings OmplUr5Planner::settingsFrom(const plugin::Params& p) {
  planning::PlannerSettings s;
  s.planner = p.get<std::string>("planner");
  s.timeout = p.get<double>("timeout");
  s.validity_resolution = p.get<double>("validity_resolution");
  s.simplify = p.get<bool>("simplify");
  s.simplify_time = p.get<double>("simplify_time");
  s.max_attempts = p.get<int>("max_attempts");
  s.approach_height = p.get<double>("approach_height");
  s.lift_height = p.get<double>("lift_height");
  s.place_height = p.get<double>("place_height");
  s.opening_margin = p.get<double>("opening_margin");
  s.cartesian_step = p.get<double>("cartesian_step");
  s.max_joint_jump = p.get<double>("max_joint_jump");
  s.close_time = p.get<double>("close_time");
  s.dense_joint_step = p.get<double>("dense_joint_step_deg") * M_PI / 180.0;
  s.dense_tcp_step = p.get<double>("dense_tcp_step");
  s.padding = p.get<double>("padding");
  s.heightmap.cell = p.get<double>("heightmap_cell");
  s.heightmap.min_height = p.get<double>("heightmap_min_height");
  return s;
}

OmplUr5Planner::OmplUr5Planner(const plugin::Params& params) {
  auto config = std::make_shared<const robot::RobotConfig>(robot::RobotConfig::load(params.path("robot")));
  planning::PlannerSettings settings = settingsFrom(params);
  // The scene heightmap covers what the camera sees.
  settings.heightmap.x_range = config->workspace_x;
  settings.heightmap.y_range = config->workspace_y;
  service_ = std::make_unique<planning::PickPlacePlanner>(config, settings);
}

planning::PickPlacePlan OmplUr5Planner::planPickPlace(const planning::PickPlaceRequest& request) const {
  // Bad input inside a request (e.g. a depth image that disagrees with its camera) is an
  // outcome for the episode, not an exception through the pipeline.
  try {
    return service_->plan(request);
  } catch (const Exception& e) {
    planning::PickPlacePlan plan;
    plan.status = planning::PlanningStatus::InvalidRequest;
    plan.reason = e.what();
    return plan;
  }
}

}  // namespace fewgrasp::ompl_ur5
