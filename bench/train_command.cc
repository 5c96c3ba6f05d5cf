#include "bench/train_command.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <thread>

#include "bench/build_info.h"
#include "bench/command.h"
#include "bench/directory_lock.h"
#include "robots/robot_loader.h"
#include "train/trainer.h"
#include "train/training_config.h"

namespace locobench::bench {
namespace {

struct TrainArgs {
  std::string config;
  std::string out;
  int jobs = 0;
  bool quiet = false;
  bool resume = false;
  int iterations = 0;
};

std::atomic<bool> g_stop{false};

extern "C" void RequestStop(int) { g_stop.store(true); }

void TrainCommand(const TrainArgs& args) {
  const train::TrainingConfig config = train::LoadTrainingConfig(args.config);
  const robots::RobotModel robot = robots::LoadRobot(config.robot);
  train::TrainerOptions options;
  options.out_dir = args.out.empty() ? "results/train/" + config.name : args.out;
  options.data_root = DataRoot();
  options.jobs = args.jobs > 0 ? args.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.resume = args.resume;
  options.progress = !args.quiet && isatty(STDERR_FILENO);
  options.max_iterations = args.iterations;
  options.stop = &g_stop;
  options.build = VersionLine();
  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
  const DirectoryLock lock(options.out_dir);  // one writer: not beside another train or a run into it
  const train::TrainerResult result = train::RunTraining(config, robot, options);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  std::printf("%s: %lld iterations, %.2fM samples, %.0f s%s; policy in %s/policy\n", config.name.c_str(),
              static_cast<long long>(result.iterations), result.samples / 1e6, result.wall_time_s,
              result.finished ? "" : " (stopped: resume with --resume)", options.out_dir.c_str());
  if (g_stop.load()) throw CLI::RuntimeError(130);
}

}  // namespace

void AddTrainCommand(CLI::App& root) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* train = root.add_subcommand("train", "train a policy with the paper's method (docs/training.md)");
  train->add_option("CONFIG", args->config, "training config (train/configs/*.json; format in docs/training.md)")
      ->required();
  train->add_option("--out", args->out, "output directory (default: results/train/NAME)")->check(NonEmptyPath());
  train->add_option("--jobs,-j", args->jobs, "environment threads (default: all cores); results do not depend on it")
      ->check(WorkerCount());
  train->add_flag("--quiet,-q", args->quiet, "no progress line (one is printed only on a terminal anyway)");
  train->add_flag("--resume", args->resume, "continue the run in --out from its checkpoint");
  train->add_option("--iterations", args->iterations, "stop after this many iterations of this call (0: to the end)")
      ->check(CLI::Range(0, 100000000));
  train->callback([args] { TrainCommand(*args); });
}

}  // namespace locobench::bench
