#include "train/minibatch.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <numeric>
#include <thread>

#include "common/error.h"

namespace locobench::train {

std::vector<int> ShuffledIndices(int n, Rng* rng) {
  std::vector<int> p(static_cast<size_t>(n));
  std::iota(p.begin(), p.end(), 0);
  for (int i = n - 1; i > 0; --i) std::swap(p[static_cast<size_t>(i)], p[static_cast<size_t>(rng->UniformInt(0, i))]);
  return p;
}

int ChunkWorkers(int num_columns, int num_threads) {
  return std::clamp(num_threads, 1, (num_columns + kGradientChunkColumns - 1) / kGradientChunkColumns);
}

ChunkSums SumOverChunks(int num_columns, int num_parameters, int num_losses, int num_threads,
                        const std::function<void(int, int, int, Eigen::VectorXf*, Eigen::VectorXd*)>& chunk_gradient) {
  LOCO_DEMAND(num_columns > 0, "an empty minibatch");
  const int chunks = (num_columns + kGradientChunkColumns - 1) / kGradientChunkColumns;
  // Kept between calls (per calling thread): a fresh 2 MB gradient per chunk and minibatch cost page faults. The
  // workers reach it through this reference (naming a thread_local in another thread gives that thread's own).
  thread_local std::vector<Eigen::VectorXf> kept_gradients;
  std::vector<Eigen::VectorXf>& gradients = kept_gradients;
  gradients.resize(static_cast<size_t>(chunks));
  for (Eigen::VectorXf& g : gradients) g.setZero(num_parameters);
  std::vector<Eigen::VectorXd> losses(static_cast<size_t>(chunks), Eigen::VectorXd::Zero(num_losses));
  auto run = [&](int worker, int c) {
    const int begin = c * kGradientChunkColumns;
    chunk_gradient(worker, begin, std::min(kGradientChunkColumns, num_columns - begin), &gradients[static_cast<size_t>(c)],
                   &losses[static_cast<size_t>(c)]);
  };
  const int threads = ChunkWorkers(num_columns, num_threads);
  if (threads == 1) {
    for (int c = 0; c < chunks; ++c) run(0, c);
  } else {
    // A worker's exception is carried to the caller (a thread that throws would end the process).
    std::exception_ptr failure;
    std::mutex failure_mutex;
    {
      std::vector<std::jthread> workers;
      for (int w = 0; w < threads; ++w) {
        workers.emplace_back([&, w] {
          try {
            for (int c = w; c < chunks; c += threads) run(w, c);
          } catch (...) {
            const std::lock_guard lock(failure_mutex);
            if (!failure) failure = std::current_exception();
          }
        });
      }
    }
    if (failure) std::rethrow_exception(failure);
  }
  ChunkSums out{gradients[0], std::move(losses[0])};
  for (int c = 1; c < chunks; ++c) {
    out.gradient += gradients[static_cast<size_t>(c)];
    out.losses += losses[static_cast<size_t>(c)];
  }
  return out;
}

}  // namespace locobench::train
