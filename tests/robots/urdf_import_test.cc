// The URDF importer's refusals (issue 16): each case is the reproduction from the issue, written as a URDF in the
// test's own directory and loaded through the real loader. A refusal must name the file and the link or joint.
#include "robots/urdf_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/error.h"
#include "robots/mesh_loader.h"
#include "robots/robot_loader.h"
#include "tests/temp_dir.h"

namespace locobench::robots {
namespace {

namespace fs = std::filesystem;

const char* kInertial =
    R"(<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>)";

// A base and one revolute arm; `arm_body` goes inside the arm's <link> (its inertial and geometry).
std::string ArmUrdf(const std::string& arm_body, const std::string& extra = "") {
  return std::string(R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base">)") +
         kInertial + R"(</link>
  <joint name="arm_joint" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="5" velocity="10"/></joint>
  <link name="arm">)" +
         arm_body + "</link>\n" + extra + "</robot>\n";
}

std::string Collision(const std::string& geometry) {
  return std::string(kInertial) + "<collision><geometry>" + geometry + "</geometry></collision>";
}

class UrdfImportTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }
  // The loader's error for `path`, or "(no error)".
  static std::string LoadError(const std::string& path, const LoadOptions& options = {}) {
    try {
      LoadRobot(path, options);
    } catch (const InputError& error) {
      return error.what();
    }
    return "(no error)";
  }
  const fs::path dir_ = testing::UniqueTempDir("urdf-import");
};

// The recursive walk overflowed the 8 MB stack at 3000–9000 links (exit 139); the walk is iterative now.
TEST_F(UrdfImportTest, TenThousandLinkChainLoads) {
  constexpr int kLinks = 10000;
  std::ostringstream urdf;
  urdf << "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n";
  for (int i = 0; i < kLinks; ++i) {
    urdf << "<link name=\"l" << i << "\">" << kInertial << "</link>\n";
    if (i > 0) {
      urdf << "<joint name=\"j" << i << "\" type=\"" << (i % 2 ? "revolute" : "fixed") << "\"><parent link=\"l" << i - 1
           << "\"/><child link=\"l" << i << "\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"0 1 0\"/>"
           << "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
    }
  }
  urdf << "</robot>\n";
  const UrdfTree tree = ImportUrdf(Write("chain.urdf", urdf.str()), {}, false, [](const std::string&) {});
  ASSERT_EQ(tree.frames.size(), static_cast<size_t>(kLinks));
  EXPECT_EQ(tree.joints.size(), static_cast<size_t>(kLinks / 2));     // every odd joint moves
  EXPECT_EQ(tree.links.size(), static_cast<size_t>(kLinks / 2 + 1));  // the rest are merged
  // Depth-first order: each movable joint's parent is the link made by the joint before it.
  for (size_t q = 1; q < tree.joints.size(); ++q) EXPECT_EQ(tree.joints[q].parent_link, tree.joints[q - 1].child_link);
  EXPECT_DOUBLE_EQ(tree.links[1].mass_kg, 2.0);      // l1 with l2 fixed to it
  EXPECT_DOUBLE_EQ(tree.links.back().mass_kg, 1.0);  // l9999 alone
}

// urdfdom accepts a link under two joints and lists it under both parents; its subtree was built twice.
TEST_F(UrdfImportTest, LinkWithTwoParentJointsIsRefusedNamingTheLinkAndBothJoints) {
  const std::string path = Write("two_parents.urdf", ArmUrdf(kInertial, R"(
  <link name="other">)" + std::string(kInertial) + R"(</link>
  <joint name="other_joint" type="continuous"><parent link="base"/><child link="other"/><axis xyz="1 0 0"/></joint>
  <joint name="second_parent" type="continuous"><parent link="other"/><child link="arm"/><axis xyz="1 0 0"/></joint>
)"));
  const std::string message = LoadError(path);
  EXPECT_NE(message.find(path + ": link[arm]: is the child of two joints"), std::string::npos) << message;
  EXPECT_NE(message.find("arm_joint"), std::string::npos) << message;
  EXPECT_NE(message.find("second_parent"), std::string::npos) << message;
}

// A NaN radius silently dropped the shape (the robot "stood" on nothing): urdfdom logs an error for values it cannot
// parse, drops the element and returns the model anyway. Negative and zero sizes were accepted.
struct BadValue {
  std::string xml;       // inside the arm's <link>
  std::string expected;  // the error after "PATH: "
};

class UrdfBadValueTest : public UrdfImportTest, public ::testing::WithParamInterface<BadValue> {};

TEST_P(UrdfBadValueTest, IsRefusedNamingLinkAndField) {
  const std::string path = Write("bad.urdf", ArmUrdf(GetParam().xml));
  const std::string message = LoadError(path);
  EXPECT_EQ(message.rfind(path + ": " + GetParam().expected, 0), 0u) << message;
}

std::string WithInertia(const std::string& inertial) { return "<inertial>" + inertial + "</inertial>"; }
const char* kInertia = R"(<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>)";

INSTANTIATE_TEST_SUITE_P(
    Shapes, UrdfBadValueTest,
    ::testing::Values(
        BadValue{Collision(R"(<sphere radius="nan"/>)"),
                 "malformed URDF: radius [nan] is not a valid float; Could not parse collision element for Link [arm]"},
        BadValue{Collision(R"(<sphere radius="inf"/>)"), "malformed URDF: radius [inf] is not a valid float"},
        BadValue{Collision(R"(<sphere radius="-0.02"/>)"),
                 "link[arm].collision.sphere.radius: must be a finite positive"},
        BadValue{Collision(R"(<box size="0.1 -0.1 0.1"/>)"),
                 "link[arm].collision.box.size[1]: must be a finite positive"},
        BadValue{Collision(R"(<box size="0.1 0.1 0"/>)"), "link[arm].collision.box.size[2]: must be a finite positive"},
        BadValue{Collision(R"(<box size="0.1 nan 0.1"/>)"), "malformed URDF:"},
        BadValue{Collision(R"(<cylinder radius="0.02" length="nan"/>)"), "malformed URDF:"},
        BadValue{Collision(R"(<cylinder radius="0" length="0.1"/>)"), "link[arm].collision.cylinder.radius: must be"},
        BadValue{Collision(R"(<cylinder radius="0.02" length="-1"/>)"), "link[arm].collision.cylinder.length: must be"},
        BadValue{"<visual><geometry><sphere radius=\"-1\"/></geometry></visual>" + std::string(kInertial),
                 "link[arm].visual.sphere.radius: must be"},
        BadValue{Collision(R"(<mesh filename="part.obj" scale="1 nan 1"/>)"), "malformed URDF:"},
        BadValue{Collision(R"(<mesh filename="part.obj" scale="0 1 1"/>)"),
                 "link[arm].collision.mesh[part.obj].scale[0]: must be finite and not zero"}));

INSTANTIATE_TEST_SUITE_P(
    Inertials, UrdfBadValueTest,
    ::testing::Values(
        BadValue{WithInertia(std::string(R"(<mass value="nan"/>)") + kInertia), "malformed URDF:"},
        BadValue{WithInertia(std::string(R"(<mass value="-1"/>)") + kInertia),
                 "link[arm].inertial.mass: must be finite and not negative [kg], got -1"},
        BadValue{
            WithInertia(R"(<mass value="1"/><inertia ixx="0.01" ixy="nan" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>)"),
            "malformed URDF:"},
        BadValue{WithInertia(std::string(R"(<origin xyz="0 nan 0"/><mass value="1"/>)") + kInertia),
                 "malformed URDF: Unable to parse component [nan] to a double (while parsing a vector value); Could "
                 "not parse inertial element for Link [arm]"}));

// Found by fuzz_urdf (kept as fuzz/corpus/urdf/joint-loop.urdf): a joint whose parent is its own child link forms a
// loop the root does not reach; urdfdom accepts it, and the walk dropped that part of the robot (Go1 without its
// rear feet) while leaking urdfdom's model (a shared_ptr cycle).
TEST_F(UrdfImportTest, AJointLoopIsRefusedNamingTheLink) {
  const std::string loop = ArmUrdf(kInertial, std::string(R"(<link name="tip">)") + kInertial + R"(</link>
  <joint name="tip_joint" type="fixed"><parent link="tip"/><child link="tip"/></joint>)");
  const std::string error = LoadError(Write("loop.urdf", loop));
  EXPECT_NE(error.find("loop.urdf: link[tip]: is not connected to the root link base (its parent joints form a loop"),
            std::string::npos)
      << error;
}

// Found by fuzz_urdf (fuzz/corpus/urdf/tinyxml-truncated-utf8.urdf): TinyXML read past the end of a file cut inside
// a UTF-8 sequence (a heap over-read under AddressSanitizer). Such a file, and one with a NUL byte, is refused first.
TEST_F(UrdfImportTest, TextThatIsNotUtf8IsRefusedBeforeTheXmlParser) {
  const std::string cut = LoadError(Write("cut.urdf", ArmUrdf(kInertial) + "<!-- \xe0"));
  EXPECT_NE(cut.find("cut.urdf: is not valid UTF-8"), std::string::npos) << cut;
  std::string nul = ArmUrdf(kInertial);
  nul.insert(nul.find("<robot"), std::string(1, '\0'));
  const std::string with_nul = LoadError(Write("nul.urdf", nul));
  EXPECT_NE(with_nul.find("nul.urdf: is not a text file (it holds a NUL byte)"), std::string::npos) << with_nul;
}

TEST_F(UrdfImportTest, ShapesWithSizesInRangeLoad) {
  EXPECT_EQ(LoadError(Write("good.urdf", ArmUrdf(Collision(R"(<cylinder radius="0.02" length="0.1"/>)")))),
            "(no error)");
}

// Mesh paths were opened anywhere (../../../../etc/passwd, file:///etc/shadow), and "not found" versus "cannot read
// mesh" told whether a file existed. Outside the roots and missing now read the same.
TEST_F(UrdfImportTest, MeshesOutsideTheUrdfFolderAndPackagesAreRefusedWithTheMissingFileWording) {
  const std::string cube = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
  Write("robot/meshes/part.obj", cube);
  const std::string outside = Write("elsewhere/secret.obj", cube);  // exists, readable, outside every root
  fs::create_directories(dir_ / "robot/links");
  fs::create_symlink(outside, dir_ / "robot/links/secret.obj");
  const std::string expected = std::string(": ") + kMeshNotFound;
  for (const std::string& uri : std::vector<std::string>{
           "../elsewhere/secret.obj", "meshes/../../elsewhere/secret.obj", "../../../../../../etc/passwd",
           "file:///etc/shadow", "file://" + outside, outside, "links/secret.obj", "meshes/missing.obj"}) {
    SCOPED_TRACE(uri);
    const std::string path = Write("robot/escape.urdf", ArmUrdf(Collision("<mesh filename=\"" + uri + "\"/>")));
    const std::string message = LoadError(path);
    EXPECT_EQ(message, path + ": link[arm].collision.mesh[" + uri + "]" + expected);
  }
  // Inside the URDF's folder, relative or absolute, the mesh loads.
  for (const std::string& uri :
       std::vector<std::string>{"meshes/part.obj", (dir_ / "robot/meshes/part.obj").string(),
                                "file://" + (dir_ / "robot/meshes/../meshes/part.obj").string()}) {
    SCOPED_TRACE(uri);
    const std::string path = Write("robot/inside.urdf", ArmUrdf(Collision("<mesh filename=\"" + uri + "\"/>")));
    EXPECT_EQ(LoadError(path), "(no error)");
  }
  // A package root is a root: the URDF in robot/urdf/ reaches robot/meshes/ through package:// and also through '..'
  // when robot/ is a package, not otherwise.
  const std::string nested =
      Write("robot/urdf/nested.urdf", ArmUrdf(Collision(R"(<mesh filename="../meshes/part.obj"/>)")));
  EXPECT_NE(LoadError(nested).find(kMeshNotFound), std::string::npos);
  LoadOptions with_package;
  with_package.package_dirs = {{"robot", (dir_ / "robot").string()}};
  EXPECT_EQ(LoadError(nested, with_package), "(no error)");
  const std::string packaged =
      Write("robot/urdf/packaged.urdf", ArmUrdf(Collision(R"(<mesh filename="package://robot/meshes/part.obj"/>)")));
  EXPECT_EQ(LoadError(packaged, with_package), "(no error)");
  const std::string escaping = Write(
      "robot/urdf/escaping.urdf", ArmUrdf(Collision(R"(<mesh filename="package://robot/../elsewhere/secret.obj"/>)")));
  EXPECT_NE(LoadError(escaping, with_package).find(kMeshNotFound), std::string::npos);
}

}  // namespace
}  // namespace locobench::robots
