// Portable deterministic randomness: the one random-draw helper of every room (terrains, episode randomisation, policy
// observation noise, network initialisation). std::mt19937_64's output sequence is fixed by the C++
// standard, but std::uniform_*_distribution is not (libstdc++ and libc++ map it differently), so every draw goes
// through the mappings below: the same seed gives byte-identical terrain on every platform.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <string_view>

namespace locobench {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  std::uint64_t Next() { return engine_(); }
  // Uniform in [0, 1): the top 53 bits of one draw.
  double Uniform01() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  // Uniform integer in [lo, hi] (inclusive), unbiased by rejection.
  std::int64_t UniformInt(std::int64_t lo, std::int64_t hi);
  // Standard normal by Box–Muller from two Uniform01 draws (one normal per call; the second is not cached, so the
  // generator's state alone determines every later draw).
  double Normal();

  // The engine's state as the standard's text form (312 numbers), and back: checkpoints resume mid-stream with it.
  std::string State() const;
  // Throws InputError("", "", ...) when `state` is not such a text.
  void SetState(const std::string& state);

 private:
  std::mt19937_64 engine_;
};

// A well-mixed 64-bit seed for one stream (a tile, a terrain type) derived from a user seed (splitmix64 finaliser).
std::uint64_t MixSeed(std::uint64_t seed, std::uint64_t stream);
// FNV-1a of a name: lets each terrain type draw from its own stream for the same user seed.
std::uint64_t HashName(std::string_view name);

}  // namespace locobench
