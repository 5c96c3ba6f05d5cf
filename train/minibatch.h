// Gradients of a loss over a minibatch, computed on fixed column chunks and summed in chunk order: the result is the
// same bits whatever the number of threads (design.md, determinism), and two cores share the work.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "common/random.h"

namespace locobench::train {

// Columns per chunk: of 64, 128, 256 and 512, 128 gave the fastest update (docs/training.md): the activations of a
// chunk stay in cache, and a minibatch still splits over two cores.
inline constexpr int kGradientChunkColumns = 128;

// A random permutation of [0, n): Fisher–Yates on the portable generator. One per update, shared by its epochs
// (rsl_rl draws it once).
std::vector<int> ShuffledIndices(int n, Rng* rng);

// Threads used for num_columns with up to num_threads requested.
int ChunkWorkers(int num_columns, int num_threads);

// Calls chunk_gradient(worker, begin, count, gradient, losses) for each chunk [begin, begin + count) of num_columns,
// each with its own zeroed gradient (num_parameters) and losses (num_losses) vectors, on ChunkWorkers(num_columns,
// num_threads) threads (worker ∈ [0, that), so that the caller can keep one scratch space per worker); returns the sum
// of the chunks' gradients and losses, added in chunk order.
struct ChunkSums {
  Eigen::VectorXf gradient;
  Eigen::VectorXd losses;
};
ChunkSums SumOverChunks(int num_columns, int num_parameters, int num_losses, int num_threads,
                        const std::function<void(int worker, int begin, int count, Eigen::VectorXf* gradient,
                                                 Eigen::VectorXd* losses)>& chunk_gradient);

}  // namespace locobench::train
