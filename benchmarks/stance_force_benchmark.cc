// Cost of builtin:trot's stance force split per control step (docs/trot.md, "How it works" step 9): the regularised
// least squares with clipping, against the torque-bounded QP (dense_qp.h), for a trot's two stance feet and for four,
// with the rear knees' bound active or not. Nothing here asserts a time.
#include <benchmark/benchmark.h>

#include "policies/builtin/stance_force.h"

namespace {

using namespace locobench::policies;
using namespace locobench::policies::builtin;

void StanceForces(benchmark::State& state) {
  const bool qp = state.range(0) != 0, four_feet = state.range(1) != 0, knee_bound = state.range(2) != 0;
  BodyWrench wrench;
  wrench.force_H = Eigen::Vector3d(15.0, -3.0, 200.0);  // Ask1's weight, pushing forward
  wrench.moment_H = Eigen::Vector3d(1.0, -2.0, 0.5);
  const std::array<Eigen::Vector3d, kNumFeet> p_CF_H{
      Eigen::Vector3d(0.2, 0.13, -0.37), Eigen::Vector3d(0.2, -0.13, -0.37), Eigen::Vector3d(-0.2, 0.13, -0.30),
      Eigen::Vector3d(-0.2, -0.13, -0.30)};
  const std::array<double, kNumFeet> weight =
      four_feet ? std::array<double, kNumFeet>{1, 1, 1, 1} : std::array<double, kNumFeet>{0, 1, 1, 0};
  StanceForceParams params;
  params.torque_limit_fraction = qp ? 0.95 : 0.0;
  std::array<FootTorqueMap, kNumFeet> torque;
  for (FootTorqueMap& m : torque) {
    // A leg's −Jᵀ at Ask1's default pose, roughly: the knee carries 0.2 N m per newton of vertical force.
    m.tau_per_force << 0.0, 0.37, -0.02, -0.37, 0.0, 0.12, -0.2, 0.0, 0.14;
    m.upper_nm = Eigen::Vector3d::Constant(25.0);
    m.lower_nm = -m.upper_nm;
  }
  if (knee_bound) torque[2].upper_nm.z() = torque[3].upper_nm.z() = 10.0;
  for (auto _ : state) benchmark::DoNotOptimize(DistributeStanceForces(wrench, p_CF_H, weight, params, &torque));
}
BENCHMARK(StanceForces)
    ->ArgNames({"qp", "four_feet", "knee_bound"})
    ->Args({0, 0, 0})
    ->Args({0, 1, 0})
    ->Args({1, 0, 0})
    ->Args({1, 1, 0})
    ->Args({1, 0, 1})
    ->Args({1, 1, 1})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
