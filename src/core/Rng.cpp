// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "core/Rng.hpp"

#include <cmath>

namespace beadpack {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Rng::Rng(std::uint64_t seed) {
  std::uint64_t x = seed;
  for (auto& word : state) word = splitmix64(x);
}

Rng Rng::stream(std::uint64_t seed, Stream purpose, std::uint64_t index) {
  // Three rounds of mixing so that neighboring (seed, purpose, index) give unrelated states.
  std::uint64_t x = seed;
  std::uint64_t key = splitmix64(x);
  x = key ^ (static_cast<std::uint64_t>(purpose) * 0xd1b54a32d192ed03ULL);
  key = splitmix64(x);
  x = key ^ (index * 0x8cb92ba72f3d8dd7ULL);
  return Rng(splitmix64(x));
}

__extension__ using u128 = unsigned __int128;

static inline std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

std::uint64_t Rng::next_u64() {
  const std::uint64_t result = rotl(state[1] * 5, 7) * 9;
  const std::uint64_t t = state[1] << 17;
  state[2] ^= state[0];
  state[3] ^= state[1];
  state[1] ^= state[2];
  state[0] ^= state[3];
  state[2] ^= t;
  state[3] = rotl(state[3], 45);
  return result;
}

double Rng::uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

std::uint64_t Rng::below(std::uint64_t n) {
  // Lemire's nearly-divisionless method.
  u128 m = static_cast<u128>(next_u64()) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      m = static_cast<u128>(next_u64()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

double Rng::normal() {
  if (has_spare_normal) {
    has_spare_normal = false;
    return spare_normal;
  }
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = uniform(-1.0, 1.0);
    v = uniform(-1.0, 1.0);
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  spare_normal = v * factor;
  has_spare_normal = true;
  return u * factor;
}

}  // namespace beadpack
