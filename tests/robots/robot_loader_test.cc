#include "robots/robot_loader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/error.h"
#include "test_paths.h"
#include "tests/temp_dir.h"

namespace locobench::robots {
namespace {

namespace fs = std::filesystem;
using testing::CorpusPackages;
using testing::CorpusRobots;
using testing::HaveSharedCorpus;
using testing::SharedDir;

std::string ReadFile(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// The URDF's own sum of <mass value="..."/>, read with a regex so it does not share code with the loader.
double SumOfUrdfMasses(const std::string& path) {
  const std::string text = ReadFile(path);
  const std::regex mass(R"re(<mass\s+value\s*=\s*"([^"]+)")re");
  double sum = 0.0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), mass); it != std::sregex_iterator(); ++it) {
    sum += std::stod((*it)[1].str());
  }
  return sum;
}

LoadOptions QuietCorpusOptions(std::vector<std::string>* warnings) {
  LoadOptions options;
  options.package_dirs = CorpusPackages();
  options.warn = [warnings](const std::string& message) { warnings->push_back(message); };
  return options;
}

TEST(RobotLoaderTest, EveryCorpusUrdfLoadsWithTheUrdfsTotalMass) {
  if (!HaveSharedCorpus()) GTEST_SKIP() << "../shared/urdf-corpus not present";
  for (const auto& robot : CorpusRobots()) {
    SCOPED_TRACE(robot.name);
    const std::string path = SharedDir() + "/urdf-corpus/" + robot.urdf;
    std::vector<std::string> warnings;
    const RobotModel model = LoadRobot(path, QuietCorpusOptions(&warnings));
    const double expected = SumOfUrdfMasses(path);
    EXPECT_NEAR(model.total_mass_kg(), expected, 1e-9 * expected);
    EXPECT_EQ(model.nq(), 12);
    for (int foot = 0; foot < 4; ++foot) EXPECT_GE(model.foot_frame(foot), 0) << "foot " << foot;
  }
}

TEST(RobotLoaderTest, CorpusGo1AndA1WarnAboutTheirMissingTrunkMesh) {
  if (!HaveSharedCorpus()) GTEST_SKIP() << "../shared/urdf-corpus not present";
  for (const std::string urdf : {"robots/go1_description/urdf/go1.urdf", "robots/a1_description/urdf/a1.urdf"}) {
    std::vector<std::string> warnings;
    LoadRobot(SharedDir() + "/urdf-corpus/" + urdf, QuietCorpusOptions(&warnings));
    ASSERT_EQ(warnings.size(), 1u) << urdf;
    EXPECT_NE(warnings[0].find("trunk.dae"), std::string::npos) << warnings[0];
  }
}

TEST(RobotLoaderTest, Go2CollisionMeshesAreLoadedAsVertices) {
  if (!HaveSharedCorpus()) GTEST_SKIP() << "../shared/urdf-corpus not present";
  std::vector<std::string> warnings;
  const RobotModel model =
      LoadRobot(SharedDir() + "/urdf-corpus/robots/go2_description/urdf/go2.urdf", QuietCorpusOptions(&warnings));
  int meshes = 0;
  for (const Link& link : model.links()) {
    for (const Geometry& geometry : link.collisions) {
      if (geometry.kind != Geometry::Kind::kMesh) continue;
      ++meshes;
      EXPECT_GE(geometry.mesh_vertices_G.size(), 4u) << geometry.mesh_path;
    }
  }
  EXPECT_GT(meshes, 0);
}

TEST(RobotLoaderTest, LoadingTwiceGivesIdenticalModels) {
  if (!HaveSharedCorpus()) GTEST_SKIP() << "../shared/urdf-corpus not present";
  for (const auto& robot : CorpusRobots()) {
    std::vector<std::string> warnings;
    const std::string path = SharedDir() + "/urdf-corpus/" + robot.urdf;
    const RobotModel a = LoadRobot(path, QuietCorpusOptions(&warnings));
    const RobotModel b = LoadRobot(path, QuietCorpusOptions(&warnings));
    ASSERT_EQ(a.links().size(), b.links().size());
    for (size_t i = 0; i < a.links().size(); ++i) {
      EXPECT_EQ(a.links()[i].name, b.links()[i].name);
      EXPECT_EQ(a.links()[i].mass_kg, b.links()[i].mass_kg);
      EXPECT_EQ(a.links()[i].p_LCom, b.links()[i].p_LCom);
      EXPECT_EQ(a.links()[i].I_Com_L, b.links()[i].I_Com_L);
      EXPECT_EQ(a.links()[i].collisions.size(), b.links()[i].collisions.size());
    }
    ASSERT_EQ(a.joints().size(), b.joints().size());
    for (size_t i = 0; i < a.joints().size(); ++i) {
      EXPECT_EQ(a.joints()[i].name, b.joints()[i].name);
      EXPECT_TRUE(a.joints()[i].X_PJ.isApprox(b.joints()[i].X_PJ, 0.0));
    }
  }
}

// A minimal two-link URDF with one fixed child, written for these tests.
std::string TinyUrdf(const std::string& base_mass, const std::string& collision_mesh = "") {
  std::string collision = collision_mesh.empty()
                              ? R"(<collision><geometry><sphere radius="0.02"/></geometry></collision>)"
                              : "<collision><geometry><mesh filename=\"" + collision_mesh + "\"/></geometry></collision>";
  return R"(<?xml version="1.0"?>
<robot name="tiny">
  <link name="base">
    <inertial><origin xyz="0.1 0 0"/><mass value=")" + base_mass + R"("/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial>
  </link>
  <joint name="arm_joint" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0.1 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="5" velocity="10"/></joint>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    )" + collision + R"(
  </link>
  <joint name="tip_fixed" type="fixed"><parent link="arm"/><child link="tip"/><origin xyz="0 0 -0.2"/></joint>
  <link name="tip">
    <inertial><mass value="0.5"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
</robot>
)";
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  static const fs::path dir = locobench::testing::UniqueTempDir("robot-loader");
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string LoadError(const std::string& path) {
  try {
    LoadRobot(path, LoadOptions{});
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(RobotLoaderTest, FixedJointMergingCombinesMassCentreAndInertia) {
  const RobotModel model = LoadRobot(WriteTemp("tiny.urdf", TinyUrdf("2")));
  ASSERT_EQ(model.links().size(), 2u);
  const Link& arm = model.links()[1];
  EXPECT_DOUBLE_EQ(arm.mass_kg, 1.5);
  // COM: (1 * 0 + 0.5 * -0.2) / 1.5 along z.
  EXPECT_NEAR(arm.p_LCom.z(), -0.2 / 3.0, 1e-15);
  // Parallel axis: each body is 0.2/3 or 0.4/3 from the common COM along z; x and y gain m d².
  const double d_arm = 0.2 / 3.0, d_tip = 0.4 / 3.0;
  const double extra = 1.0 * d_arm * d_arm + 0.5 * d_tip * d_tip;
  EXPECT_NEAR(arm.I_Com_L(0, 0), 0.0011 + extra, 1e-15);
  EXPECT_NEAR(arm.I_Com_L(1, 1), 0.0011 + extra, 1e-15);
  EXPECT_NEAR(arm.I_Com_L(2, 2), 0.0011, 1e-15);
  ASSERT_TRUE(model.FindFrame("tip").has_value());
  const Frame& tip = model.frames()[static_cast<size_t>(*model.FindFrame("tip"))];
  EXPECT_EQ(tip.link, 1);
  EXPECT_NEAR(tip.X_LF.translation().z(), -0.2, 1e-15);
  EXPECT_EQ(model.joints()[0].effort_limit, 5.0);
  EXPECT_EQ(model.joints()[0].velocity_limit, 10.0);
}

TEST(RobotLoaderTest, TruncatedUrdfIsAnErrorNamingTheFile) {
  const std::string text = TinyUrdf("2");
  const std::string path = WriteTemp("truncated.urdf", text.substr(0, text.size() / 2));
  const std::string message = LoadError(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("malformed URDF"), std::string::npos) << message;
}

TEST(RobotLoaderTest, NegativeMassIsAnErrorNamingLinkAndField) {
  const std::string path = WriteTemp("negative_mass.urdf", TinyUrdf("-2"));
  const std::string message = LoadError(path);
  EXPECT_NE(message.find(path + ": link[base].inertial.mass: must be finite and not negative [kg], got -2"),
            std::string::npos)
      << message;
}

TEST(RobotLoaderTest, NonPositiveDefiniteInertiaIsAnError) {
  std::string text = TinyUrdf("2");
  text.replace(text.find("izz=\"0.03\""), 10, "izz=\"-0.03\"");
  const std::string path = WriteTemp("bad_inertia.urdf", text);
  const std::string message = LoadError(path);
  EXPECT_NE(message.find("link[base].inertial.inertia: is not positive definite"), std::string::npos) << message;
}

TEST(RobotLoaderTest, MissingCollisionMeshIsAnErrorNamingTheMesh) {
  const std::string path = WriteTemp("missing_mesh.urdf", TinyUrdf("2", "meshes/nowhere.stl"));
  const std::string message = LoadError(path);
  EXPECT_NE(message.find("link[arm].collision.mesh[meshes/nowhere.stl]"), std::string::npos) << message;
  EXPECT_NE(message.find("no such mesh file"), std::string::npos) << message;
}

TEST(RobotLoaderTest, UnknownPackageIsAnErrorForCollisionMeshes) {
  const std::string path = WriteTemp("unknown_package.urdf", TinyUrdf("2", "package://nowhere/a.stl"));
  EXPECT_NE(LoadError(path).find("unknown package"), std::string::npos);
}

// robot.json keys are checked: a misspelt key (here "pd_gain", and "kP" inside pd_gains) is an error naming it, not a
// silently ignored setting; a value of the wrong type names its field.
TEST(RobotLoaderTest, RobotJsonRejectsUnknownKeysAndWrongTypes) {
  WriteTemp("tiny.urdf", TinyUrdf("2"));
  const std::string top = WriteTemp("misspelt.json", R"({"urdf": "tiny.urdf", "pd_gain": {"kp": 30}})");
  EXPECT_NE(LoadError(top).find("misspelt.json: pd_gain: unknown field"), std::string::npos) << LoadError(top);
  const std::string nested = WriteTemp("nested.json", R"({"urdf": "tiny.urdf", "pd_gains": {"kP": 30}})");
  EXPECT_NE(LoadError(nested).find("pd_gains.kP: unknown field"), std::string::npos) << LoadError(nested);
  const std::string typed = WriteTemp("typed.json", R"({"urdf": "tiny.urdf", "termination": {"max_tilt_rad": "1"}})");
  EXPECT_NE(LoadError(typed).find("termination.max_tilt_rad: must be a number, got string"), std::string::npos)
      << LoadError(typed);
  const std::string good = WriteTemp("good.json", R"({"urdf": "tiny.urdf", "pd_gains": {"kp": 30, "kd": 1}, "comment": ["free-form"]})");
  EXPECT_EQ(LoadError(good), "(no error)");
}

TEST(RobotLoaderTest, UnknownRobotNameIsAnError) {
  EXPECT_NE(LoadError("no_such_robot").find("no such robot"), std::string::npos);
}

}  // namespace
}  // namespace locobench::robots
