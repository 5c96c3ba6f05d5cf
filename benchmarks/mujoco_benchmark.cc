// Bullet's rates beside MuJoCo's on the same scenes: robots/go1/go1.urdf standing under the same explicit PD
// (kp = 2·robot.json kp, kd, no feed-forward, torques clamped to the URDF efforts) as ground_benchmark's BM_Stand, on
// the scenes of ground_scenes.h, the stepped ones both as their sampled heightfield (an hfield) and as their exact
// geometry (one box per flat rectangle, terrains::StepTops). The only program that links MuJoCo (Debian's
// libmujoco-dev 2.2.2); CMake skips it when MuJoCo is absent. Figures go in docs/performance.md; nothing is asserted.
//
// The model: MuJoCo's own URDF import (fixed joints fused, visuals dropped), saved as MJCF, given a free joint, the
// physics step of the episodes (5 ms), robot geoms that collide with the ground only, and the ground. Solver settings
// are MuJoCo's defaults (Newton, pyramidal cones, up to 100 iterations).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "benchmarks/ground_scenes.h"
#include "benchmarks/benchmark_robots.h"
#include "terrains/step_faces.h"

namespace {

using namespace locobench;
using benchmarks::Scene;
using benchmarks::Scenes;

const robots::RobotModel& Go1() { return benchmarks::Robot(0); }

std::filesystem::path TempDir() {
  static const std::filesystem::path dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "mujoco_benchmark_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    return std::filesystem::path(pattern);
  }();
  return dir;
}

mjModel* Load(const std::filesystem::path& path) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (m == nullptr) throw std::runtime_error(path.string() + ": " + error);
  return m;
}

// Go1 as MJCF text, from MuJoCo's URDF import.
std::string Go1Mjcf() {
  mjModel* m = Load(std::filesystem::path(LOCOBENCH_SOURCE_DIR) / "robots/go1/go1.urdf");
  const std::filesystem::path saved = TempDir() / "go1_from_urdf.xml";
  char error[1000] = "";
  if (!mj_saveLastXML(saved.c_str(), m, error, sizeof(error))) throw std::runtime_error(error);
  mj_deleteModel(m);
  std::stringstream text;
  text << std::ifstream(saved).rdbuf();
  return text.str();
}

// Inserts `what` right after the first occurrence of `tag`'s opening element.
void InsertAfterOpening(std::string* xml, const std::string& tag, const std::string& what) {
  const std::size_t at = xml->find("<" + tag);
  if (at == std::string::npos) throw std::runtime_error("no <" + tag + "> in the MJCF");
  xml->insert(xml->find('>', at) + 1, what);
}

struct Built {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  ~Built() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
};

// The scene's model; `boxes` false puts a stepped scene in as its sampled heightfield.
std::unique_ptr<Built> Build(const Scene& scene, bool boxes) {
  std::string xml = Go1Mjcf();
  std::unique_ptr<terrains::Heightfield> hf = benchmarks::MakeScene(scene, !boxes);
  std::ostringstream ground, asset;
  ground.precision(17);
  asset.precision(17);
  ground << "\n<geom name=\"ground\" contype=\"0\" conaffinity=\"1\" ";
  if (!hf) {
    ground << "type=\"plane\" size=\"0 0 1\"/>";
  } else if (hf->steps() != nullptr) {
    const double bottom = hf->steps()->min_height_m() - 1.0;
    int k = 0;
    for (const terrains::StepTop& t : terrains::StepTops(*hf->steps())) {
      ground << (k++ ? "\n<geom contype=\"0\" conaffinity=\"1\" " : "") << "type=\"box\" size=\""
             << 0.5 * (t.x1_m - t.x0_m) << " " << 0.5 * (t.y1_m - t.y0_m) << " " << 0.5 * (t.z_m - bottom)
             << "\" pos=\"" << 0.5 * (t.x0_m + t.x1_m) << " " << 0.5 * (t.y0_m + t.y1_m) << " "
             << 0.5 * (t.z_m + bottom) << "\"/>";
    }
  } else {
    // Elevations are normalised to [0, 1] and scaled by size[2]; the geom sits at the lowest height.
    const Eigen::Vector2d half = 0.5 * hf->size_m(), centre = hf->centre_m();
    const double range = std::max(hf->max_height_m() - hf->min_height_m(), 1e-6);
    asset << "\n<asset><hfield name=\"terrain\" nrow=\"" << hf->ny() << "\" ncol=\"" << hf->nx() << "\" size=\""
          << half.x() << " " << half.y() << " " << range << " 1\"/></asset>";
    ground << "type=\"hfield\" hfield=\"terrain\" pos=\"" << centre.x() << " " << centre.y() << " "
           << hf->min_height_m() << "\"/>";
  }
  // MuJoCo fuses the URDF's root link into the world (static, its inertia dropped): put the world's robot content
  // into a free trunk body with the trunk's inertial, then the ground beside it.
  const robots::Link& trunk = Go1().links()[0];
  const Eigen::Matrix3d& I = trunk.I_Com_L;
  std::ostringstream body;
  body.precision(17);
  body << "\n<body name=\"trunk\"><freejoint/><inertial pos=\"" << trunk.p_LCom.transpose() << "\" mass=\""
       << trunk.mass_kg << "\" fullinertia=\"" << I(0, 0) << " " << I(1, 1) << " " << I(2, 2) << " " << I(0, 1) << " "
       << I(0, 2) << " " << I(1, 2) << "\"/>";
  InsertAfterOpening(&xml, "worldbody", body.str());
  xml.insert(xml.find("</worldbody>"), "</body>" + ground.str() + "\n");
  // Robot geoms touch the ground only (Bullet's World filters self-collision the same way).
  InsertAfterOpening(&xml, "mujoco", asset.str() + "\n<option timestep=\"0.005\"/>\n<default><geom contype=\"1\" "
                                                   "conaffinity=\"0\" friction=\"1 0.005 0.0001\"/></default>");
  const std::filesystem::path path = TempDir() / (std::string(scene.name) + (boxes ? "_boxes" : "") + ".xml");
  std::ofstream(path) << xml;
  auto built = std::make_unique<Built>();
  built->m = Load(path);
  if (hf && hf->steps() == nullptr) {
    const mjModel* m = built->m;
    const double range = m->hfield_size[2];
    // Row r is y = −half_y + r·cell, column c is x: the order of Heightfield's samples.
    for (int k = 0; k < m->hfield_nrow[0] * m->hfield_ncol[0]; ++k)
      m->hfield_data[m->hfield_adr[0] + k] = static_cast<float>((hf->heights_m()[k] - hf->min_height_m()) / range);
  }
  built->d = mj_makeData(built->m);
  return built;
}

void BM_MujocoStand(benchmark::State& state) {
  const Scene& scene = Scenes()[static_cast<std::size_t>(state.range(0))];
  const bool boxes = state.range(1) == 1;
  const auto built = Build(scene, boxes);
  mjModel* m = built->m;
  mjData* d = built->d;
  const robots::RobotModel& robot = Go1();
  const auto& c = robot.config();
  std::vector<int> qpos(robot.nq()), dof(robot.nq());
  for (const robots::Joint& joint : robot.joints()) {
    const int id = mj_name2id(m, mjOBJ_JOINT, joint.name.c_str());
    if (id < 0) throw std::runtime_error("MuJoCo model has no joint " + joint.name);
    qpos[joint.q_index] = m->jnt_qposadr[id];
    dof[joint.q_index] = m->jnt_dofadr[id];
  }
  // Free joint first: base position and orientation (w, x, y, z), then the legs at the default pose.
  const double x = scene.stand_x_m;
  std::unique_ptr<terrains::Heightfield> hf = benchmarks::MakeScene(scene, !boxes);
  d->qpos[0] = x;
  d->qpos[2] = (hf ? hf->HeightAt(x, 0.0) : 0.0) + c.spawn_base_height_m;
  d->qpos[3] = 1.0;
  for (int i = 0; i < robot.nq(); ++i) d->qpos[qpos[i]] = c.default_q[i];
  auto step = [&] {
    for (int i = 0; i < robot.nq(); ++i) {
      const double tau = 2.0 * c.kp[i] * (c.default_q[i] - d->qpos[qpos[i]]) - c.kd[i] * d->qvel[dof[i]];
      d->qfrc_applied[dof[i]] = std::clamp(tau, -c.effort_limit[i], c.effort_limit[i]);
    }
    mj_step(m, d);
  };
  for (int i = 0; i < 200; ++i) step();
  double contacts = 0.0;
  for (auto _ : state) {
    step();
    contacts += d->ncon;
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["contacts_per_step"] = contacts / static_cast<double>(state.iterations());
  state.counters["base_z_m"] = d->qpos[2];
  state.SetLabel(std::string("go1/") + scene.name + (hf && hf->steps() == nullptr && !scene.plane &&
                                                             terrains::FindTerrainType(scene.spec.type).stepped
                                                         ? "/heightfield"
                                                         : boxes ? "/boxes" : ""));
}

void Args(benchmark::internal::Benchmark* b) {
  for (int scene = 0; scene < static_cast<int>(Scenes().size()); ++scene) {
    b->Args({scene, 0});
    const Scene& s = Scenes()[static_cast<std::size_t>(scene)];
    if (!s.plane && terrains::FindTerrainType(s.spec.type).stepped) b->Args({scene, 1});
  }
}
BENCHMARK(BM_MujocoStand)->Apply(Args)->Unit(benchmark::kMicrosecond)->MinTime(0.5);

}  // namespace

BENCHMARK_MAIN();
