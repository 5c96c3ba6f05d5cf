#include "policies/builtin/leg_ik.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "common/error.h"

namespace locobench::policies::builtin {
namespace {

constexpr double kAxisTolerance = 1e-6;

// Rotation about +x by a: (y, z) turns counter-clockwise.
Eigen::Vector3d RotX(double a, const Eigen::Vector3d& v) {
  const double c = std::cos(a), s = std::sin(a);
  return {v.x(), c * v.y() - s * v.z(), s * v.y() + c * v.z()};
}
// Rotation about +y by a: x' = c x + s z, z' = −s x + c z.
Eigen::Vector3d RotY(double a, const Eigen::Vector3d& v) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x() + s * v.z(), v.y(), -s * v.x() + c * v.z()};
}
// Angle of a vector in the sagittal (x, z) plane; Ry(a) maps angle α to α − a.
double SagittalAngle(double x, double z) { return std::atan2(z, x); }

std::string ModelFile(const robots::RobotModel& model) {
  return model.config().robot_json_path.empty() ? model.config().urdf_path : model.config().robot_json_path;
}

double AxisSign(const robots::RobotModel& model, const robots::Joint& joint, const Eigen::Vector3d& expected,
                const char* role) {
  const Eigen::Matrix3d R = joint.X_PJ.linear();
  if (!R.isApprox(Eigen::Matrix3d::Identity(), kAxisTolerance)) {
    throw InputError(ModelFile(model), "joint " + joint.name,
                     std::string("leg IK needs an unrotated joint frame for the ") + role + " joint");
  }
  if (joint.type != robots::JointType::kRevolute && joint.type != robots::JointType::kContinuous) {
    throw InputError(ModelFile(model), "joint " + joint.name, std::string("the ") + role + " joint must be revolute");
  }
  const double dot = joint.axis_J.normalized().dot(expected);
  if (std::abs(std::abs(dot) - 1.0) > kAxisTolerance) {
    std::ostringstream msg;
    msg << "leg IK needs the " << role << " axis along ±" << (expected.x() != 0.0 ? "x" : "y") << ", got ("
        << joint.axis_J.transpose() << ")";
    throw InputError(ModelFile(model), "joint " + joint.name, msg.str());
  }
  return dot > 0.0 ? 1.0 : -1.0;
}

// Sagittal-plane constants of the hip–knee–foot chain: |w(θ3)|² = |k|² + |c|² + 2(A cos θ3 + B sin θ3).
struct Sagittal {
  double k_sq, c_sq, A, B;
};
Sagittal SagittalConstants(const LegGeometry& leg) {
  const double kx = leg.p_HK.x(), kz = leg.p_HK.z(), cx = leg.p_KF.x(), cz = leg.p_KF.z();
  return {kx * kx + kz * kz, cx * cx + cz * cz, kx * cx + kz * cz, kx * cz - kz * cx};
}

// Solves θ from the (possibly adjusted) target; `adjust` = true moves the target into the workspace.
Eigen::Vector3d Solve(const LegGeometry& leg, const Eigen::Vector3d& p_BF, bool adjust, double extension_ratio,
                      bool* adjusted) {
  Eigen::Vector3d r = p_BF - leg.p_BA;
  const double d = leg.lateral_offset_m();

  // Abduction: in the abduction frame the foot is at (s_x, d, s_z) with s_z < 0; (r_y, r_z) = Rx(θ1)(d, s_z).
  double rho = std::hypot(r.y(), r.z());
  const double rho_min = std::abs(d) + 1e-6;
  if (rho < rho_min) {
    if (!adjust) {
      std::ostringstream msg;
      msg << "foot target (" << p_BF.transpose() << ") is " << rho << " m from the abduction axis, less than the "
          << "lateral offset " << std::abs(d) << " m";
      throw std::domain_error(msg.str());
    }
    // Push the target radially away from the axis (straight down if it sits on it).
    const double scale = rho > 1e-9 ? rho_min / rho : 0.0;
    r.y() = rho > 1e-9 ? r.y() * scale : 0.0;
    r.z() = rho > 1e-9 ? r.z() * scale : -rho_min;
    rho = rho_min;
    *adjusted = true;
  }
  const double s_z = -std::sqrt(std::max(0.0, rho * rho - d * d));
  const double theta1 = std::atan2(r.z(), r.y()) - std::atan2(s_z, d);

  // Hip and knee in the sagittal plane of the abduction frame: u = s − p_AH = Ry(θ2)·w(θ3).
  double ux = r.x() - leg.p_AH.x();
  double uz = s_z - leg.p_AH.z();
  double D = std::hypot(ux, uz);
  const Sagittal sg = SagittalConstants(leg);
  const double M = std::hypot(sg.A, sg.B);
  const double D_max = std::sqrt(sg.k_sq + sg.c_sq + 2.0 * M);
  const double D_min = std::sqrt(std::max(0.0, sg.k_sq + sg.c_sq - 2.0 * M));
  double D_lo = D_min, D_hi = D_max;
  if (adjust) {
    D_hi = extension_ratio * D_max;
    D_lo = std::min(D_min + (1.0 - extension_ratio) * D_max, D_hi);
  }
  if (D < D_lo || D > D_hi) {
    if (!adjust) {
      std::ostringstream msg;
      msg << "foot target (" << p_BF.transpose() << ") is " << D << " m from the hip joint in the leg plane, outside "
          << "the reachable [" << D_min << ", " << D_max << "] m";
      throw std::domain_error(msg.str());
    }
    const double D_new = std::clamp(D, D_lo, D_hi);
    if (D > 1e-9) {
      ux *= D_new / D;
      uz *= D_new / D;
    } else {
      ux = 0.0;
      uz = -D_new;
    }
    D = D_new;
    *adjusted = true;
  }
  const double E = 0.5 * (D * D - sg.k_sq - sg.c_sq);
  const double psi = std::atan2(sg.B, sg.A);
  const double delta = std::acos(std::clamp(E / M, -1.0, 1.0));

  // Of the two knee solutions ψ ± δ (mirror images about the hip–foot line), take the knee-backward one: the knee
  // point a = Ry(θ2)·p_HK lies behind the line to the foot u, i.e. a_x u_z − a_z u_x > 0.
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_cross = -std::numeric_limits<double>::infinity();
  for (double sign : {-1.0, 1.0}) {
    const double theta3 = psi + sign * delta;
    const Eigen::Vector3d w = leg.p_HK + RotY(theta3, leg.p_KF);
    const double theta2 = SagittalAngle(w.x(), w.z()) - SagittalAngle(ux, uz);
    const Eigen::Vector3d a = RotY(theta2, leg.p_HK);
    const double cross = a.x() * uz - a.z() * ux;
    if (cross > best_cross) {
      best_cross = cross;
      best = {theta1, theta2, theta3};
    }
  }
  // Wrap into (−π, π] so that the angles compare with joint limits.
  for (int i = 0; i < 3; ++i) best[i] = std::remainder(best[i], 2.0 * std::numbers::pi);
  return best;
}

}  // namespace

double LegGeometry::min_sagittal_reach_m() const {
  const Sagittal sg = SagittalConstants(*this);
  return std::sqrt(std::max(0.0, sg.k_sq + sg.c_sq - 2.0 * std::hypot(sg.A, sg.B)));
}

double LegGeometry::max_sagittal_reach_m() const {
  const Sagittal sg = SagittalConstants(*this);
  return std::sqrt(sg.k_sq + sg.c_sq + 2.0 * std::hypot(sg.A, sg.B));
}

LegGeometry ExtractLegGeometry(const robots::RobotModel& model, int foot) {
  LOCO_DEMAND(foot >= 0 && foot < 4, "foot index out of range");
  const int frame_index = model.foot_frame(foot);
  LOCO_DEMAND(frame_index >= 0, "foot frame not resolved");
  const robots::Frame& frame = model.frames()[static_cast<size_t>(frame_index)];

  // Joints from the foot up to the base.
  std::vector<int> chain;
  for (int l = frame.link; model.links()[static_cast<size_t>(l)].parent_link >= 0;
       l = model.links()[static_cast<size_t>(l)].parent_link) {
    chain.push_back(model.links()[static_cast<size_t>(l)].joint);
  }
  if (chain.size() != 3) {
    throw InputError(ModelFile(model), "foot " + frame.name,
                     "leg IK needs 3 joints between the base and the foot, found " + std::to_string(chain.size()));
  }
  const robots::Joint& abd = model.joints()[static_cast<size_t>(chain[2])];
  const robots::Joint& hip = model.joints()[static_cast<size_t>(chain[1])];
  const robots::Joint& knee = model.joints()[static_cast<size_t>(chain[0])];

  LegGeometry leg;
  leg.foot = foot;
  leg.q_index = {abd.q_index, hip.q_index, knee.q_index};
  leg.axis_sign = {AxisSign(model, abd, Eigen::Vector3d::UnitX(), "abduction"),
                   AxisSign(model, hip, Eigen::Vector3d::UnitY(), "hip"),
                   AxisSign(model, knee, Eigen::Vector3d::UnitY(), "knee")};
  leg.p_BA = abd.X_PJ.translation();
  leg.p_AH = hip.X_PJ.translation();
  leg.p_HK = knee.X_PJ.translation();
  leg.p_KF = frame.X_LF.translation();
  const std::array<const robots::Joint*, 3> joints{&abd, &hip, &knee};
  for (size_t i = 0; i < 3; ++i) {
    // The limits are on q; in θ = sign·q they swap when the axis is negative. Kept in q here.
    leg.lower[i] = joints[i]->lower;
    leg.upper[i] = joints[i]->upper;
  }
  if (leg.thigh_length_m() < 1e-3 || leg.calf_length_m() < 1e-3) {
    throw InputError(ModelFile(model), "foot " + frame.name, "leg IK needs a thigh and a calf of non-zero length");
  }
  return leg;
}

Eigen::Vector3d LegForwardKinematics(const LegGeometry& leg, const Eigen::Vector3d& q_leg) {
  const Eigen::Vector3d theta = q_leg.cwiseProduct(Eigen::Vector3d(leg.axis_sign[0], leg.axis_sign[1], leg.axis_sign[2]));
  return leg.p_BA + RotX(theta[0], leg.p_AH + RotY(theta[1], leg.p_HK + RotY(theta[2], leg.p_KF)));
}

Eigen::Matrix3d LegJacobian(const LegGeometry& leg, const Eigen::Vector3d& q_leg) {
  const Eigen::Vector3d s(leg.axis_sign[0], leg.axis_sign[1], leg.axis_sign[2]);
  const Eigen::Vector3d theta = q_leg.cwiseProduct(s);
  // Points and axes in B: each column is axis × (p_foot − p_joint), times the axis sign.
  const Eigen::Vector3d p_F = LegForwardKinematics(leg, q_leg);
  const Eigen::Vector3d p_H = leg.p_BA + RotX(theta[0], leg.p_AH);
  const Eigen::Vector3d p_K = leg.p_BA + RotX(theta[0], leg.p_AH + RotY(theta[1], leg.p_HK));
  const Eigen::Vector3d x_B = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y_B = RotX(theta[0], Eigen::Vector3d::UnitY());
  Eigen::Matrix3d J;
  J.col(0) = s[0] * x_B.cross(p_F - leg.p_BA);
  J.col(1) = s[1] * y_B.cross(p_F - p_H);
  J.col(2) = s[2] * y_B.cross(p_F - p_K);
  return J;
}

Eigen::Vector3d SolveLegIk(const LegGeometry& leg, const Eigen::Vector3d& p_BF) {
  bool adjusted = false;
  const Eigen::Vector3d theta = Solve(leg, p_BF, false, 1.0, &adjusted);
  return theta.cwiseProduct(Eigen::Vector3d(leg.axis_sign[0], leg.axis_sign[1], leg.axis_sign[2]));
}

LegIkResult SolveLegIkClamped(const LegGeometry& leg, const Eigen::Vector3d& p_BF, double extension_ratio) {
  LOCO_DEMAND(extension_ratio > 0.0 && extension_ratio <= 1.0, "extension ratio must be in (0, 1]");
  LegIkResult result;
  const Eigen::Vector3d theta = Solve(leg, p_BF, true, extension_ratio, &result.clamped);
  result.q = theta.cwiseProduct(Eigen::Vector3d(leg.axis_sign[0], leg.axis_sign[1], leg.axis_sign[2]));
  for (int i = 0; i < 3; ++i) {
    const double clamped = std::clamp(result.q[i], leg.lower[static_cast<size_t>(i)], leg.upper[static_cast<size_t>(i)]);
    if (clamped != result.q[i]) result.clamped = true;
    result.q[i] = clamped;
  }
  return result;
}

}  // namespace locobench::policies::builtin
