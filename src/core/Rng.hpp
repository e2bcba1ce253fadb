// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>

namespace beadpack {

/// What a random stream is used for. Each purpose gets its own stream derived from the run's
/// seed, so that enabling a feature or changing the thread count never shifts another draw.
enum class Stream : std::uint64_t {
  Sizes = 1,
  Species = 2,
  Positions = 3,
  Velocities = 4,
  Parking = 5,
  Events = 6,
  Bootstrap = 7,
  Seeds = 8,
};

/// xoshiro256** (Blackman & Vigna 2018) seeded through SplitMix64. Our own distributions
/// (not <random>'s, whose algorithms differ between standard libraries) keep every draw
/// identical across builds on the same platform. Plain data: copy it to checkpoint it.
class Rng {
 public:
  /// The stream for one purpose of one run; `index` separates e.g. layers or seeds.
  static Rng stream(std::uint64_t seed, Stream purpose, std::uint64_t index = 0);

  explicit Rng(std::uint64_t seed);

  std::uint64_t next_u64();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [0, n) without modulo bias; n > 0.
  std::uint64_t below(std::uint64_t n);
  /// Standard normal (Marsaglia polar method).
  double normal();

  std::array<std::uint64_t, 4> state{};
  bool has_spare_normal = false;
  double spare_normal = 0.0;
};

/// SplitMix64 step: a good 64-bit mixer, used to derive seeds.
std::uint64_t splitmix64(std::uint64_t& x);

}  // namespace beadpack
