#include "bench/results_directory.h"

#include "bench/build_info.h"
#include "reports/height_grid.h"
#include "reports/results_dir.h"
#include "terrains/heightfield.h"

namespace locobench::bench {
namespace {

reports::HeightGrid ToHeightGrid(const terrains::Heightfield& hf) {
  // Heightfield samples sit on grid vertices; the plot's cells are centred on them.
  reports::HeightGrid grid;
  grid.nx = hf.nx();
  grid.ny = hf.ny();
  grid.cell_m = hf.cell_size_m();
  grid.origin_W = hf.origin_m() - Eigen::Vector2d::Constant(hf.cell_size_m() / 2.0);
  grid.heights_m = hf.heights_m();
  return grid;
}

}  // namespace

reports::Context MakeContext(const Suite& suite, int jobs) {
  reports::Context context;
  context.locobench_version = Version();
  context.git_commit = GitCommit();
  context.build_type = BuildType();
  context.bullet_version = BulletVersion();
  context.host = HostName();
  context.cpu = CpuDescription();
  context.created_utc = UtcNowIso8601();
  context.jobs = jobs;
  context.suite = suite.resolved;
  context.seeds = suite.seeds;
  return context;
}

reports::Results WriteResultsDirectory(const Suite& suite, RunOutput run, reports::Context context,
                                       const std::string& dir) {
  reports::Results results;
  results.context = std::move(context);
  results.episodes = std::move(run.episodes);
  for (const KeptEpisode& kept : run.kept) {
    reports::EpisodeRow* row = nullptr;
    for (auto& candidate : results.episodes) {
      if (candidate.id == kept.spec.id) row = &candidate;
    }
    std::optional<reports::HeightGrid> grid;
    if (const auto terrain = MakeEpisodeTerrain(suite, kept.spec)) grid = ToHeightGrid(*terrain);
    reports::WriteEpisodeArtifacts(dir, kept.record, row, grid);
  }
  reports::WriteResultsDirectory(dir, &results);
  return results;
}

}  // namespace locobench::bench
