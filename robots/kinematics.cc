#include "robots/kinematics.h"

#include "common/error.h"

namespace locobench::robots {

Eigen::Isometry3d JointMotion(const Joint& joint, double q_i) {
  Eigen::Isometry3d X_JC = Eigen::Isometry3d::Identity();
  if (joint.type == JointType::kPrismatic) {
    X_JC.translation() = joint.axis_J * q_i;
  } else {
    X_JC.linear() = Eigen::AngleAxisd(q_i, joint.axis_J).toRotationMatrix();
  }
  return X_JC;
}

std::vector<Eigen::Isometry3d> ComputeLinkPoses(const RobotModel& model, const Eigen::Isometry3d& X_WB,
                                                const Eigen::VectorXd& q) {
  LOCO_DEMAND(q.size() == model.nq(), "q has the wrong size");
  const auto& links = model.links();
  std::vector<Eigen::Isometry3d> X_WL(links.size(), Eigen::Isometry3d::Identity());
  // Links are stored parents first, so one pass suffices.
  for (size_t i = 0; i < links.size(); ++i) {
    const Link& link = links[i];
    if (link.parent_link < 0) {
      X_WL[i] = X_WB;
      continue;
    }
    const Joint& joint = model.joints()[static_cast<size_t>(link.joint)];
    X_WL[i] = X_WL[static_cast<size_t>(link.parent_link)] * joint.X_PJ * JointMotion(joint, q[joint.q_index]);
  }
  return X_WL;
}

Eigen::Isometry3d FramePose(const RobotModel& model, const std::vector<Eigen::Isometry3d>& X_WL, int frame) {
  const Frame& f = model.frames().at(static_cast<size_t>(frame));
  return X_WL[static_cast<size_t>(f.link)] * f.X_LF;
}

Eigen::Matrix3Xd FramePositionJacobian(const RobotModel& model, const std::vector<Eigen::Isometry3d>& X_WL,
                                       int frame) {
  Eigen::Matrix3Xd J = Eigen::Matrix3Xd::Zero(3, model.nq());
  const Eigen::Vector3d p_WF = FramePose(model, X_WL, frame).translation();
  // Walk from the frame's link to the base; each joint on the way moves the frame.
  for (int l = model.frames()[static_cast<size_t>(frame)].link; model.links()[static_cast<size_t>(l)].parent_link >= 0;
       l = model.links()[static_cast<size_t>(l)].parent_link) {
    const Joint& joint = model.joints()[static_cast<size_t>(model.links()[static_cast<size_t>(l)].joint)];
    // The joint axis is fixed in the child link frame (rotation about the axis leaves it unchanged).
    const Eigen::Vector3d axis_W = X_WL[static_cast<size_t>(l)].linear() * joint.axis_J;
    if (joint.type == JointType::kPrismatic) {
      J.col(joint.q_index) = axis_W;
    } else {
      J.col(joint.q_index) = axis_W.cross(p_WF - X_WL[static_cast<size_t>(l)].translation());
    }
  }
  return J;
}

}  // namespace locobench::robots
