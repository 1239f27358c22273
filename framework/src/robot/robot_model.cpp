#include "fewgrasp/robot/robot_model.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "fewgrasp/core/atomic_file.h"
#include "fewgrasp/core/error.h"

namespace fewgrasp::robot {

namespace {

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

/// Throws InputError when the joints' parent -> child links form a cycle (a link its own
/// ancestor, also a joint whose child is its parent). urdfdom links a link to its children by
/// shared_ptr before it looks for the root, so such a cycle is a reference cycle, and when
/// urdfdom then fails (e.g. "two root links") it returns null and the cycle leaks with nothing
/// left to cut it (found by tests/fuzz/fuzz_urdf). Text TinyXML cannot read is left to urdfdom,
/// which reports it.
void refuseJointCycles(const std::string& xml, const std::string& source) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
  if (!robot) return;
  std::map<std::string, std::vector<std::string>> children;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const TiXmlElement* child = j->FirstChildElement("child");
    const char* p = parent ? parent->Attribute("link") : nullptr;
    const char* c = child ? child->Attribute("link") : nullptr;
    if (p && c) children[p].push_back(c);
  }
  // Depth-first search with an explicit stack (a URDF may hold a chain of a million joints);
  // a link met again while it is on the current path closes a cycle.
  std::map<std::string, int> state;  // 0 unseen, 1 on the path, 2 done
  for (const auto& entry : children) {
    if (state[entry.first] != 0) continue;
    std::vector<std::pair<std::string, std::size_t>> path{{entry.first, 0}};
    state[entry.first] = 1;
    while (!path.empty()) {
      auto& [link, next] = path.back();
      const std::vector<std::string>& kids = children[link];
      if (next == kids.size()) {
        state[link] = 2;
        path.pop_back();
        continue;
      }
      const std::string c = kids[next++];
      if (state[c] == 1) {
        std::string cycle;
        auto it = std::find_if(path.begin(), path.end(), [&](const auto& e) { return e.first == c; });
        for (; it != path.end(); ++it) cycle += it->first + " -> ";
        throw InputError(source + ": invalid URDF: joints form a cycle " + cycle + c +
                         " (a link its own ancestor); expected one tree");
      }
      if (state[c] == 0) {
        state[c] = 1;
        path.emplace_back(c, 0);
      }
    }
  }
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// Reads the collision primitives of a link; meshes are refused because FCL would need a
/// BVH per mesh and a mesh is a surface (a box inside it is no contact), see REFERENCE 7.
std::vector<LinkShape> readShapes(const urdf::Link& link, const std::string& source) {
  std::vector<LinkShape> shapes;
  std::vector<urdf::CollisionSharedPtr> all = link.collision_array;
  if (all.empty() && link.collision) all.push_back(link.collision);
  for (const auto& c : all) {
    if (!c || !c->geometry) continue;
    LinkShape s;
    s.origin = toEigen(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        s.type = ShapeType::Box;
        s.dims = {b.dim.x, b.dim.y, b.dim.z};
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        s.type = ShapeType::Cylinder;
        s.dims = {cy.radius, cy.length, 0};
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& sp = static_cast<const urdf::Sphere&>(*c->geometry);
        s.type = ShapeType::Sphere;
        s.dims = {sp.radius, 0, 0};
        break;
      }
      default:
        throw InputError(source + ": link '" + link.name +
                         "': mesh collision geometry is not supported; expected box, cylinder or sphere");
    }
    if ((s.dims.array() < 0).any() || s.dims.x() <= 0) {
      throw InputError(source + ": link '" + link.name + "': collision geometry with a non-positive size");
    }
    shapes.push_back(s);
  }
  return shapes;
}

}  // namespace

double LinkShape::boundingRadius() const {
  switch (type) {
    case ShapeType::Box: return 0.5 * dims.norm();
    case ShapeType::Cylinder: return std::hypot(dims.x(), 0.5 * dims.y());
    case ShapeType::Sphere: return dims.x();
  }
  return 0;
}

RobotModel RobotModel::fromUrdfFile(const std::filesystem::path& file, const ChainNames& chain) {
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file.string() + ": URDF file not found (expected a readable .urdf file)");
  }
  return fromUrdfString(readTextFile(file), file.string(), chain);
}

RobotModel RobotModel::fromUrdfString(const std::string& xml, const std::string& source,
                                      const ChainNames& chain) {
  // urdfdom returns null on any error and only logs the reason (REFERENCE 7), so a null
  // model must become an exception here or callers crash later on a null pointer.
  refuseJointCycles(xml, source);
  urdf::ModelInterfaceSharedPtr urdf;
  try {
    urdf = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    throw InputError(source + ": invalid URDF: " + e.what());
  }
  if (!urdf) {
    throw InputError(source + ": invalid URDF: urdfdom could not parse it (its reason is logged "
                     "just above); expected a well-formed <robot> with links and joints");
  }
  // urdfdom links parents to children by shared_ptr, so joints that form a cycle (a link its
  // own ancestor) make a reference cycle that outlives the model: cut every link's child
  // lists when this function returns, whatever it returns (found by tests/fuzz/fuzz_urdf).
  struct CutChildLinks {
    urdf::ModelInterface& model;
    ~CutChildLinks() {
      for (auto& [name, link] : model.links_) {
        if (!link) continue;
        link->child_links.clear();
        link->child_joints.clear();
      }
    }
  } cut_child_links{*urdf};
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) throw InputError(source + ": invalid URDF: no root link");

  RobotModel m;
  m.name_ = urdf->getName();
  m.source_ = source;

  // Parents-first order (depth-first from the root), so FK is one forward pass.
  std::function<void(const urdf::LinkConstSharedPtr&, int)> visit =
      [&](const urdf::LinkConstSharedPtr& link, int parent) {
        ModelLink ml;
        ml.name = link->name;
        ml.parent = parent;
        ml.shapes = readShapes(*link, source);
        if (const urdf::JointConstSharedPtr j = link->parent_joint) {
          ml.joint_name = j->name;
          ml.joint_origin = toEigen(j->parent_to_joint_origin_transform);
          ml.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
          switch (j->type) {
            case urdf::Joint::FIXED: ml.motion = LinkMotion::Fixed; break;
            case urdf::Joint::REVOLUTE: ml.motion = LinkMotion::ArmJoint; break;
            case urdf::Joint::PRISMATIC: ml.motion = LinkMotion::Finger; break;
            default:
              throw InputError(source + ": joint '" + j->name +
                               "': unsupported type; expected revolute (arm), prismatic (finger) or fixed");
          }
          if (ml.motion != LinkMotion::Fixed) {
            if (ml.axis.norm() < 1e-9) throw InputError(source + ": joint '" + j->name + "': zero axis");
            ml.axis.normalize();
          }
        }
        const int index = int(m.links_.size());
        m.links_.push_back(ml);
        for (const auto& child : link->child_links) visit(child, index);
      };
  visit(root, -1);
  if (m.links_.size() != urdf->links_.size()) {
    std::vector<std::string> unreached;
    for (const auto& [name, link] : urdf->links_)
      if (m.linkIndex(name) < 0) unreached.push_back(name);
    throw InputError(source + ": invalid URDF: link(s) " + joinNames(unreached) + " not reachable from the root '" +
                     root->name + "' (their joints form a cycle); expected one tree");
  }

  std::vector<std::string> link_names;
  for (const auto& l : m.links_) link_names.push_back(l.name);
  auto need = [&](const std::string& name, const char* role) {
    const int i = m.linkIndex(name);
    if (i < 0) {
      throw InputError(source + ": " + role + " link '" + name + "' not found; links are " + joinNames(link_names));
    }
    return i;
  };
  m.base_ = need(chain.base_link, "chain base");
  m.tip_ = need(chain.tip_link, "chain tip");
  m.tcp_ = need(chain.tcp_link, "TCP");
  if (m.base_ != 0) {
    throw InputError(source + ": chain base '" + chain.base_link + "' must be the URDF root link ('" +
                     m.links_[0].name + "')");
  }

  // Walk tip -> base: exactly six revolute joints with limits.
  std::vector<int> chain_links;
  for (int i = m.tip_; i != m.base_; i = m.links_[i].parent) {
    if (i < 0) throw InputError(source + ": tip '" + chain.tip_link + "' does not descend from the base");
    if (m.links_[i].motion == LinkMotion::Finger) {
      throw InputError(source + ": joint '" + m.links_[i].joint_name + "' is prismatic inside the arm chain");
    }
    if (m.links_[i].motion == LinkMotion::ArmJoint) chain_links.push_back(i);
  }
  std::reverse(chain_links.begin(), chain_links.end());
  if (chain_links.size() != std::size_t(kArmDof)) {
    throw InputError(source + ": chain " + chain.base_link + " -> " + chain.tip_link + " has " +
                     std::to_string(chain_links.size()) + " revolute joints; expected 6");
  }
  for (int k = 0; k < kArmDof; ++k) {
    ModelLink& l = m.links_[chain_links[k]];
    l.arm_index = k;
    const urdf::JointConstSharedPtr j = urdf->getJoint(l.joint_name);
    if (!j->limits || !(j->limits->upper > j->limits->lower) || !(j->limits->velocity > 0)) {
      throw InputError(source + ": joint '" + l.joint_name +
                       "': needs <limit> with lower < upper and velocity > 0");
    }
    m.joint_names_.push_back(l.joint_name);
    m.lower_[k] = j->limits->lower;
    m.upper_[k] = j->limits->upper;
    m.velocity_[k] = j->limits->velocity;
    m.effort_[k] = j->limits->effort;
  }
  // Revolute joints off the chain would be silently frozen at zero: refuse them.
  for (const auto& l : m.links_) {
    if (l.motion == LinkMotion::ArmJoint && l.arm_index < 0) {
      throw InputError(source + ": revolute joint '" + l.joint_name + "' is not on the chain " +
                       chain.base_link + " -> " + chain.tip_link);
    }
    if (l.motion == LinkMotion::Finger) {
      const urdf::JointConstSharedPtr j = urdf->getJoint(l.joint_name);
      if (!j->limits || !(j->limits->upper > 0)) {
        throw InputError(source + ": finger joint '" + l.joint_name + "': needs <limit> with upper > 0");
      }
      const double opening = 2.0 * j->limits->upper;
      m.max_opening_ = m.max_opening_ == 0 ? opening : std::min(m.max_opening_, opening);
    }
  }

  // TCP must be rigid on the tip.
  Eigen::Isometry3d tip_to_tcp = Eigen::Isometry3d::Identity();
  int i = m.tcp_;
  for (; i != m.tip_; i = m.links_[i].parent) {
    if (i < 0 || m.links_[i].motion != LinkMotion::Fixed) {
      throw InputError(source + ": TCP link '" + chain.tcp_link + "' must hang from tip '" + chain.tip_link +
                       "' by fixed joints only");
    }
    tip_to_tcp = m.links_[i].joint_origin * tip_to_tcp;
  }
  m.tip_to_tcp_ = tip_to_tcp;
  return m;
}

int RobotModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return int(i);
  return -1;
}

int RobotModel::requireLink(const std::string& name) const {
  const int i = linkIndex(name);
  if (i < 0) {
    std::vector<std::string> names;
    for (const auto& l : links_) names.push_back(l.name);
    throw InputError(source_ + ": no link named '" + name + "'; links are " + joinNames(names));
  }
  return i;
}

bool RobotModel::withinLimits(const JointVector& q, double tolerance) const {
  return ((q.array() >= lower_.array() - tolerance) && (q.array() <= upper_.array() + tolerance)).all();
}

void forwardKinematics(const RobotModel& model, RobotData& data, const JointVector& q, double opening) {
  const auto& links = model.links();
  data.link_poses.resize(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    const ModelLink& l = links[i];
    if (l.parent < 0) {
      data.link_poses[i].setIdentity();
      continue;
    }
    Eigen::Isometry3d t = data.link_poses[l.parent] * l.joint_origin;
    switch (l.motion) {
      case LinkMotion::ArmJoint:
        t.linear() = t.linear() * Eigen::AngleAxisd(q[l.arm_index], l.axis).toRotationMatrix();
        break;
      case LinkMotion::Finger:
        t.translation() += t.linear() * (0.5 * opening * l.axis);
        break;
      default: break;
    }
    data.link_poses[i] = t;
  }
}

Eigen::Isometry3d tcpPose(const RobotModel& model, const JointVector& q) {
  RobotData data(model);
  forwardKinematics(model, data, q, 0.0);
  return data.link_poses[model.tcpIndex()];
}

}  // namespace fewgrasp::robot
