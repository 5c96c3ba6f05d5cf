#include "robots/urdf_import.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <set>

#include "common/error.h"
#include "common/input_file.h"
#include "common/json_fields.h"
#include "common/utf8.h"
#include "robots/mesh_loader.h"

namespace locobench::robots {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// urdfdom reports why a file is malformed only through console_bridge's global log; capture it for the error.
// console_bridge's handler is process-global, hence the lock.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
    errors = errors || level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR;
  }
  std::string messages;
  bool errors = false;
};

// Physical bounds of a robot model (docs/robots.md "Physical bounds"): far beyond any legged robot (Spot 32 kg and
// about 1 m long, ANYmal 50 kg), far below where Bullet's float64 solver loses its digits. A value past them is a typo
// or a unit error, and a model built from it diverges with the policy blamed.
constexpr double kMaxLinkMassKg = 1e4;
constexpr double kMaxInertiaKgM2 = 1e4;
constexpr double kMaxOffsetM = 100.0;

urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& path) {
  const std::string xml = ReadInputFile(path, "the URDF file");
  // TinyXML (under urdfdom) steps over a UTF-8 sequence by its lead byte and reads past the end of a file cut inside
  // one (a heap over-read found by fuzz_urdf, fuzz/corpus/urdf/tinyxml-truncated-utf8.urdf): only text goes to it.
  CheckUtf8(xml, path, "");
  if (xml.find('\0') != std::string::npos) throw InputError(path, "", "is not a text file (it holds a NUL byte)");
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  CapturingHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr parsed = urdf::parseURDF(xml);
  console_bridge::useOutputHandler(previous);
  // urdfdom links hold their children by shared_ptr: a joint loop (a link its own ancestor) is a reference cycle that
  // would leak the model (LeakSanitizer, fuzz_urdf). The model handed out cuts every link's child pointers when its
  // last user lets go, whether the import succeeded or not.
  urdf::ModelInterfaceSharedPtr model;
  if (parsed) {
    model = urdf::ModelInterfaceSharedPtr(parsed.get(), [parsed](urdf::ModelInterface* m) mutable {
      for (auto& [name, link] : m->links_) {
        link->child_links.clear();
        link->child_joints.clear();
      }
      parsed.reset();
    });
  }
  // urdfdom logs an error and drops the element for a value it cannot parse ("nan", "inf": a collision shape or an
  // inertial silently gone) yet still returns the model: an error logged is a malformed file too.
  if (!model || handler.errors) {
    throw InputError(path, "", "malformed URDF: " + (handler.messages.empty() ? "urdfdom rejected it" : handler.messages));
  }
  return model;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

struct MassContribution {
  double mass_kg;
  Eigen::Vector3d p_LCom;
  Eigen::Matrix3d I_Com_L;
};

double SmallestEigenvalue(const Eigen::Matrix3d& I) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues().minCoeff();
}

class TreeBuilder {
 public:
  TreeBuilder(std::string path, const std::map<std::string, std::string>& package_dirs, bool load_visuals,
              const std::function<void(const std::string&)>& warn)
      : path_(std::move(path)),
        urdf_dir_(std::filesystem::path(path_).parent_path().string()),
        package_dirs_(package_dirs),
        load_visuals_(load_visuals),
        warn_(warn) {}

  UrdfTree Build(const urdf::ModelInterface& model) {
    const urdf::LinkConstSharedPtr root = model.getRoot();
    if (!root) throw InputError(path_, "", "the URDF has no root link");
    CheckOneParentEach(model);
    tree_.links.push_back(Link{});
    tree_.links[0].name = root->name;
    contributions_.emplace_back();
    // Depth first with an explicit stack: a recursive walk overflowed the stack on chains of a few thousand links.
    // Children are pushed in reverse so that they are taken in urdfdom's order, which fixes the q order.
    std::vector<Pending> stack{Pending{root.get(), nullptr, 0, Eigen::Isometry3d::Identity()}};
    while (!stack.empty()) {
      const Pending next = stack.back();
      stack.pop_back();
      Visit(next, &stack);
    }
    CheckEveryLinkReached(model, root->name);
    for (size_t i = 0; i < tree_.links.size(); ++i) Combine(i);
    return std::move(tree_);
  }

 private:
  // A URDF link still to visit: reached through `joint` (null for the root) from model link `owner`, whose frame
  // sees the joint (or, for the root, the link) at X_OJ.
  struct Pending {
    const urdf::Link* link;
    const urdf::Joint* joint;
    int owner;
    Eigen::Isometry3d X_OJ;
  };

  // urdfdom accepts a link that is the child of two joints and lists it under both parents, so the walk would
  // build its subtree twice (Go1 with one: 16 bodies, 14.98 kg).
  void CheckOneParentEach(const urdf::ModelInterface& model) const {
    std::map<std::string, std::string> parent_joint;
    for (const auto& [name, joint] : model.joints_) {
      const auto [it, inserted] = parent_joint.emplace(joint->child_link_name, name);
      if (!inserted) {
        throw InputError(path_, "link[" + joint->child_link_name + "]",
                         "is the child of two joints, " + it->second + " and " + name +
                             " (a URDF is a tree: each link has at most one parent joint)");
      }
    }
  }

  // urdfdom accepts a joint loop that the root does not reach (a link that is its own ancestor: the fuzzer's
  // `<parent link="RL_foot"/>` on RL_foot's own joint) and the walk would silently drop that part of the robot.
  void CheckEveryLinkReached(const urdf::ModelInterface& model, const std::string& root) const {
    if (tree_.frames.size() == model.links_.size()) return;
    std::set<std::string> reached;
    for (const Frame& frame : tree_.frames) reached.insert(frame.name);
    for (const auto& [name, link] : model.links_) {
      if (reached.count(name)) continue;
      throw InputError(
          path_, "link[" + name + "]",
          "is not connected to the root link " + root + " (its parent joints form a loop; a URDF is a tree)");
    }
  }

  // Adds the pending link to the model: a movable joint starts a new model link, a fixed one merges it into its
  // owner. Its children go onto `stack`.
  void Visit(const Pending& pending, std::vector<Pending>* stack) {
    const urdf::Link& urdf_link = *pending.link;
    CheckUtf8(urdf_link.name, path_, "link[" + urdf_link.name + "]");
    if (pending.joint != nullptr) CheckUtf8(pending.joint->name, path_, "joint[" + pending.joint->name + "]");
    int owner = pending.owner;
    Eigen::Isometry3d X_OU = pending.X_OJ;
    if (pending.joint != nullptr && pending.joint->type != urdf::Joint::FIXED) {
      owner = AddJoint(*pending.joint, urdf_link, pending.owner, pending.X_OJ);
      X_OU = Eigen::Isometry3d::Identity();
    }
    Link& link = tree_.links[static_cast<size_t>(owner)];
    if (urdf_link.name != link.name) link.merged_links.push_back(urdf_link.name);
    tree_.frames.push_back(Frame{urdf_link.name, owner, X_OU});
    AddInertial(urdf_link, owner, X_OU);
    for (const auto& collision : urdf_link.collision_array) {
      CheckPose(collision->origin, "link[" + urdf_link.name + "].collision.origin");
      if (auto geometry = MakeGeometry(urdf_link.name, *collision->geometry, X_OU * ToIsometry(collision->origin), true)) {
        tree_.links[static_cast<size_t>(owner)].collisions.push_back(std::move(*geometry));
      }
    }
    for (const auto& visual : urdf_link.visual_array) {
      CheckPose(visual->origin, "link[" + urdf_link.name + "].visual.origin");
      if (auto geometry = MakeGeometry(urdf_link.name, *visual->geometry, X_OU * ToIsometry(visual->origin), false)) {
        tree_.links[static_cast<size_t>(owner)].visuals.push_back(std::move(*geometry));
      }
    }
    for (auto joint = urdf_link.child_joints.rbegin(); joint != urdf_link.child_joints.rend(); ++joint) {
      const urdf::Joint& urdf_joint = **joint;
      CheckPose(urdf_joint.parent_to_joint_origin_transform, "joint[" + urdf_joint.name + "].origin");
      const urdf::LinkConstSharedPtr child = FindChild(urdf_link, urdf_joint.child_link_name);
      stack->push_back(
          Pending{child.get(), &urdf_joint, owner, X_OU * ToIsometry(urdf_joint.parent_to_joint_origin_transform)});
    }
  }

  // A movable joint from model link `owner` (at X_OJ in its frame) to a new model link for `child`; its index.
  int AddJoint(const urdf::Joint& urdf_joint, const urdf::Link& child, int owner, const Eigen::Isometry3d& X_OJ) {
    Joint joint;
    joint.name = urdf_joint.name;
    joint.parent_link = owner;
    joint.X_PJ = X_OJ;
    joint.axis_J = Eigen::Vector3d(urdf_joint.axis.x, urdf_joint.axis.y, urdf_joint.axis.z);
    const std::string field = "joint[" + joint.name + "]";
    if (joint.axis_J.norm() < 1e-12) throw InputError(path_, field + ".axis", "must not be zero");
    joint.axis_J.normalize();
    switch (urdf_joint.type) {
      case urdf::Joint::REVOLUTE:
        joint.type = JointType::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        joint.type = JointType::kContinuous;
        break;
      case urdf::Joint::PRISMATIC:
        joint.type = JointType::kPrismatic;
        break;
      default:
        throw InputError(path_, field + ".type", "only revolute, continuous, prismatic and fixed joints are supported");
    }
    joint.lower = -kInf;
    joint.upper = kInf;
    joint.effort_limit = kInf;
    joint.velocity_limit = kInf;
    if (const auto& limits = urdf_joint.limits) {
      if (joint.type != JointType::kContinuous) {
        joint.lower = limits->lower;
        joint.upper = limits->upper;
        if (joint.lower > joint.upper) throw InputError(path_, field + ".limit", "lower is above upper");
      }
      // URDF uses effort 0 / velocity 0 for "not given".
      if (limits->effort > 0.0) joint.effort_limit = limits->effort;
      if (limits->velocity > 0.0) joint.velocity_limit = limits->velocity;
    }
    const int child_index = static_cast<int>(tree_.links.size());
    joint.child_link = child_index;
    joint.q_index = static_cast<int>(tree_.joints.size());
    tree_.joints.push_back(joint);
    Link child_link;
    child_link.name = child.name;
    child_link.parent_link = owner;
    child_link.joint = joint.q_index;
    tree_.links.push_back(std::move(child_link));
    contributions_.emplace_back();
    return child_index;
  }

  void CheckPose(const urdf::Pose& pose, const std::string& field) const {
    for (const double v : {pose.position.x, pose.position.y, pose.position.z, pose.rotation.x, pose.rotation.y,
                           pose.rotation.z, pose.rotation.w}) {
      if (!std::isfinite(v)) throw InputError(path_, field, "must be finite");
    }
    for (const double v : {pose.position.x, pose.position.y, pose.position.z}) {
      if (std::abs(v) > kMaxOffsetM) {
        throw InputError(path_, field,
                         "is " + FormatNumber(v) + " m from its parent; the bound is " + FormatNumber(kMaxOffsetM) +
                             " m (docs/robots.md \"Physical bounds\")");
      }
    }
  }

  // A shape's size: finite and positive (urdfdom reads "nan" and "-1" without complaint; Bullet then drops the shape
  // or builds an inside-out one, and the robot "stands" on nothing).
  void CheckSize(double value, const std::string& field) const {
    if (!(std::isfinite(value) && value > 0.0)) {
      throw InputError(path_, field, "must be a finite positive size [m], got " + FormatNumber(value));
    }
    if (value > kMaxOffsetM) {
      throw InputError(path_, field,
                       "must be at most " + FormatNumber(kMaxOffsetM) +
                           " m (docs/robots.md \"Physical bounds\"), got " + FormatNumber(value));
    }
  }

  urdf::LinkConstSharedPtr FindChild(const urdf::Link& parent, const std::string& name) const {
    for (const auto& child : parent.child_links) {
      if (child->name == name) return child;
    }
    LOCO_DEMAND(false, "urdfdom child link " + name + " missing");
    return nullptr;
  }

  void AddInertial(const urdf::Link& urdf_link, int owner, const Eigen::Isometry3d& X_OU) {
    if (!urdf_link.inertial) return;
    const urdf::Inertial& inertial = *urdf_link.inertial;
    const std::string field = "link[" + urdf_link.name + "].inertial";
    if (!(std::isfinite(inertial.mass) && inertial.mass >= 0.0)) {
      throw InputError(path_, field + ".mass",
                       "must be finite and not negative [kg], got " + FormatNumber(inertial.mass));
    }
    if (inertial.mass > kMaxLinkMassKg) {
      throw InputError(path_, field + ".mass",
                       "must be at most " + FormatNumber(kMaxLinkMassKg) +
                           " kg (docs/robots.md \"Physical bounds\"), got " + FormatNumber(inertial.mass));
    }
    CheckPose(inertial.origin, field + ".origin");
    for (const auto& [name, value] :
         {std::pair{"ixx", inertial.ixx}, std::pair{"ixy", inertial.ixy}, std::pair{"ixz", inertial.ixz},
          std::pair{"iyy", inertial.iyy}, std::pair{"iyz", inertial.iyz}, std::pair{"izz", inertial.izz}}) {
      if (!(std::isfinite(value) && std::abs(value) <= kMaxInertiaKgM2)) {
        throw InputError(path_, field + ".inertia." + name,
                         "must be finite and at most " + FormatNumber(kMaxInertiaKgM2) + " kg m² in size, got " +
                             FormatNumber(value));
      }
    }
    Eigen::Matrix3d I_U;
    I_U << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy, inertial.iyz, inertial.ixz,
        inertial.iyz, inertial.izz;
    // Real URDFs give dummy links singular inertias (Unitree's base: every entry 1e-6); that is harmless once the
    // link is merged into a real body, so a single inertial only has to be positive semi-definite. The merged body
    // must be positive definite (Combine).
    if (SmallestEigenvalue(I_U) < -1e-12 * I_U.norm()) {
      throw InputError(path_, field + ".inertia", "is not positive definite (negative principal moment)");
    }
    const Eigen::Isometry3d X_OI = X_OU * ToIsometry(inertial.origin);
    contributions_[static_cast<size_t>(owner)].push_back(
        MassContribution{inertial.mass, X_OI.translation(), X_OI.linear() * I_U * X_OI.linear().transpose()});
  }

  // Sum of rigid bodies about their common centre of mass (parallel-axis theorem).
  void Combine(size_t index) {
    Link& link = tree_.links[index];
    double mass_kg = 0.0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (const auto& c : contributions_[index]) {
      mass_kg += c.mass_kg;
      moment += c.mass_kg * c.p_LCom;
    }
    const std::string field = "link[" + link.name + "]";
    if (!(mass_kg > 0.0)) {
      throw InputError(path_, field + ".inertial.mass",
                       "must be positive (a moving body, with the links fixed to it, has no mass)");
    }
    link.mass_kg = mass_kg;
    link.p_LCom = moment / mass_kg;
    link.I_Com_L.setZero();
    for (const auto& c : contributions_[index]) {
      const Eigen::Vector3d d = c.p_LCom - link.p_LCom;
      link.I_Com_L += c.I_Com_L + c.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    if (!(SmallestEigenvalue(link.I_Com_L) > 0.0)) {
      throw InputError(path_, field + ".inertial.inertia", "is not positive definite (with the links fixed to it)");
    }
  }

  std::optional<Geometry> MakeGeometry(const std::string& link_name, const urdf::Geometry& urdf_geometry,
                                       const Eigen::Isometry3d& X_LG, bool is_collision) {
    const std::string field = "link[" + link_name + "]." + (is_collision ? "collision" : "visual");
    Geometry geometry;
    geometry.X_LG = X_LG;
    geometry.source_link = link_name;
    switch (urdf_geometry.type) {
      case urdf::Geometry::SPHERE:
        geometry.kind = Geometry::Kind::kSphere;
        geometry.radius_m = static_cast<const urdf::Sphere&>(urdf_geometry).radius;
        CheckSize(geometry.radius_m, field + ".sphere.radius");
        return geometry;
      case urdf::Geometry::BOX: {
        const auto& dim = static_cast<const urdf::Box&>(urdf_geometry).dim;
        geometry.kind = Geometry::Kind::kBox;
        geometry.box_size_m = Eigen::Vector3d(dim.x, dim.y, dim.z);
        for (int k = 0; k < 3; ++k) CheckSize(geometry.box_size_m[k], field + ".box.size[" + std::to_string(k) + "]");
        return geometry;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(urdf_geometry);
        geometry.kind = Geometry::Kind::kCylinder;
        geometry.radius_m = cylinder.radius;
        geometry.length_m = cylinder.length;
        CheckSize(geometry.radius_m, field + ".cylinder.radius");
        CheckSize(geometry.length_m, field + ".cylinder.length");
        return geometry;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(urdf_geometry);
        geometry.kind = Geometry::Kind::kMesh;
        geometry.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        const std::string mesh_field = field + ".mesh[" + mesh.filename + "]";
        // A negative scale mirrors a mesh (URDFs use it for left/right parts); zero flattens it to nothing.
        for (int k = 0; k < 3; ++k) {
          if (!(std::isfinite(geometry.mesh_scale[k]) && geometry.mesh_scale[k] != 0.0)) {
            throw InputError(path_, mesh_field + ".scale[" + std::to_string(k) + "]",
                             "must be finite and not zero, got " + FormatNumber(geometry.mesh_scale[k]));
          }
        }
        if (!is_collision && !load_visuals_) {
          // Not read now: a replay that draws it later skips it with a warning when the path is empty.
          try {
            geometry.mesh_path = ResolveMeshUri(mesh.filename, urdf_dir_, package_dirs_);
          } catch (const std::runtime_error&) {
          }
          return geometry;
        }
        try {
          geometry.mesh_path = ResolveMeshUri(mesh.filename, urdf_dir_, package_dirs_);
          std::vector<Eigen::Vector3d> vertices = LoadMeshVertices(geometry.mesh_path, geometry.mesh_scale);
          if (is_collision) geometry.mesh_vertices_G = std::move(vertices);
        } catch (const std::runtime_error& error) {
          if (is_collision) throw InputError(path_, mesh_field, error.what());
          warn_(path_ + ": " + mesh_field + ": " + error.what() + " (visual mesh skipped)");
          return std::nullopt;
        }
        return geometry;
      }
    }
    return std::nullopt;
  }

  std::string path_;
  std::string urdf_dir_;
  const std::map<std::string, std::string>& package_dirs_;
  bool load_visuals_;
  const std::function<void(const std::string&)>& warn_;
  UrdfTree tree_;
  std::vector<std::vector<MassContribution>> contributions_;
};

}  // namespace

UrdfTree ImportUrdf(const std::string& urdf_path, const std::map<std::string, std::string>& package_dirs,
                    bool load_visual_meshes, const std::function<void(const std::string&)>& warn) {
  const urdf::ModelInterfaceSharedPtr model = ParseUrdf(urdf_path);
  return TreeBuilder(urdf_path, package_dirs, load_visual_meshes, warn).Build(*model);
}

}  // namespace locobench::robots
