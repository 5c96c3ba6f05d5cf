// A 2.5 kg quadruped the size of Solo12, written into a test's own directory with the PD gains the test asks for:
// the robot of issue 16's divergence story (a user's robot.json at Kp 3 with Kd 0.2 blew up at dt 0.005 s; Kd 0.05
// stood). Masses, link lengths and inertias are those of Solo12 in Gepetto/example-robot-data
// (robots/solo_description/robots/solo12.urdf, BSD-3-Clause): base 1.161 kg, shoulder and upper leg 0.1485 kg each,
// lower leg 0.0307 kg, foot 0.0069 kg, upper and lower leg 0.16 m; its efforts (1000 N·m) too, so that nothing but the
// gains keeps the PD in check. Collision shapes are primitives (a base box, foot spheres) instead of its STL meshes.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace locobench::testing {

namespace internal {

inline std::string SoloLeg(const std::string& leg, double x, double y) {
  const double s = y > 0 ? 1.0 : -1.0;  // left legs at +y
  char text[4096];
  std::snprintf(text, sizeof text, R"(
  <joint name="%1$s_HAA" type="revolute"><parent link="base_link"/><child link="%1$s_SHOULDER"/>
    <origin xyz="%2$g %3$g 0"/><axis xyz="1 0 0"/><limit effort="1000" lower="-1.2" upper="1.2" velocity="1000"/></joint>
  <link name="%1$s_SHOULDER"><inertial><origin xyz="%4$g %5$g 0"/><mass value="0.14853845"/>
    <inertia ixx="0.00003024" ixy="0" ixz="0" iyy="0.00041193" iyz="0" izz="0.00041107"/></inertial></link>
  <joint name="%1$s_HFE" type="revolute"><parent link="%1$s_SHOULDER"/><child link="%1$s_UPPER_LEG"/>
    <origin xyz="0 %6$g 0"/><axis xyz="0 1 0"/><limit effort="1000" lower="-3" upper="3" velocity="1000"/></joint>
  <link name="%1$s_UPPER_LEG"><inertial><origin xyz="0 %7$g -0.078707"/><mass value="0.14853845"/>
    <inertia ixx="0.00041107" ixy="0" ixz="0" iyy="0.00041193" iyz="0" izz="0.00003024"/></inertial></link>
  <joint name="%1$s_KFE" type="revolute"><parent link="%1$s_UPPER_LEG"/><child link="%1$s_LOWER_LEG"/>
    <origin xyz="0 %8$g -0.16"/><axis xyz="0 1 0"/><limit effort="1000" lower="-3" upper="3" velocity="1000"/></joint>
  <link name="%1$s_LOWER_LEG"><inertial><origin xyz="0 %9$g -0.08928215"/><mass value="0.03070001"/>
    <inertia ixx="0.00012024" ixy="0" ixz="0" iyy="0.00012029" iyz="0" izz="0.00000216"/></inertial></link>
  <joint name="%1$s_ANKLE" type="fixed"><parent link="%1$s_LOWER_LEG"/><child link="%1$s_FOOT"/>
    <origin xyz="0 %10$g -0.16"/></joint>
  <link name="%1$s_FOOT"><inertial><mass value="0.00693606"/>
    <inertia ixx="0.00000057" ixy="0" ixz="0" iyy="0.00000084" iyz="0" izz="0.00000053"/></inertial>
    <collision><geometry><sphere radius="0.016"/></geometry></collision></link>
)",
                leg.c_str(), x, y, x > 0 ? -0.078707 : 0.078707, s * 0.01, s * 0.014, s * 0.01935853, s * 0.03745,
                s * 0.00787644, s * 0.008);
  return text;
}

}  // namespace internal

// Writes solo.urdf and robot.json (gains kp [N·m/rad], kd [N·m·s/rad]) into `dir`; returns the robot.json path.
// Standing pose: HFE 0.8, KFE −1.6 rad (a 0.239 m base height with the 0.016 m foot spheres on the ground).
inline std::string WriteSoloSizedRobot(const std::filesystem::path& dir, double kp, double kd) {
  std::filesystem::create_directories(dir);
  std::ofstream urdf(dir / "solo.urdf");
  urdf << R"(<?xml version="1.0"?>
<robot name="solo_sized">
  <link name="base_link"><inertial><mass value="1.16115091"/>
    <inertia ixx="0.00578574" ixy="0" ixz="0" iyy="0.01938108" iyz="0" izz="0.02476124"/></inertial>
    <collision><geometry><box size="0.40 0.12 0.06"/></geometry></collision></link>)"
       << internal::SoloLeg("FL", 0.1946, 0.0875) << internal::SoloLeg("FR", 0.1946, -0.0875)
       << internal::SoloLeg("HL", -0.1946, 0.0875) << internal::SoloLeg("HR", -0.1946, -0.0875) << "</robot>\n";
  std::ofstream json(dir / "robot.json");
  json << R"({
  "schema_version": 1, "name": "solo_sized", "urdf": "solo.urdf", "base_link": "base_link",
  "foot_links": ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"],
  "default_joint_angles_rad": {
    "FL_HAA": 0, "FL_HFE": 0.8, "FL_KFE": -1.6, "FR_HAA": 0, "FR_HFE": 0.8, "FR_KFE": -1.6,
    "HL_HAA": 0, "HL_HFE": 0.8, "HL_KFE": -1.6, "HR_HAA": 0, "HR_HFE": 0.8, "HR_KFE": -1.6
  },
  "pd_gains": {"kp": )"
       << kp << R"(, "kd": )" << kd << R"(},
  "nominal_base_height_m": 0.239, "spawn_base_height_m": 0.26, "gravity_compensation": true,
  "termination": {"contact_links": ["base_link"], "max_tilt_rad": 1.0, "min_base_height_m": 0.08}
})";
  return (dir / "robot.json").string();
}

}  // namespace locobench::testing
