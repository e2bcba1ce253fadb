// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>

#include "core/Errors.hpp"
#include "core/Packing.hpp"
#include "core/Rng.hpp"

namespace beadpack::test {

/// The message of the InputError `action` throws, or "<no InputError>"; any other exception
/// escapes and fails the test.
inline std::string input_error_message(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  }
  return "<no InputError>";
}

/// Same bits (so -0.0 differs from 0.0, and a last-digit change shows).
inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// Every field of the spheres bit for bit (the container is not compared: files do not hold it).
inline bool same_spheres(const Packing& a, const Packing& b) {
  if (a.size() != b.size() || a.species_names != b.species_names || a.id != b.id ||
      a.species != b.species)
    return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!same_bits(a.r[i], b.r[i])) return false;
    for (int k = 0; k < 3; ++k) {
      if (!same_bits(a.x[i][k], b.x[i][k])) return false;
    }
  }
  return true;
}

/// A double whose shortest decimal form is long and awkward: a random mantissa times a power
/// of ten in [10^-9, 10^3), either sign (with a few exact zeros and negative zeros).
inline double awkward_double(Rng& rng) {
  const auto kind = rng.below(20);
  if (kind == 0) return 0.0;
  if (kind == 1) return -0.0;
  const double magnitude =
      rng.uniform(1.0, 10.0) * std::pow(10.0, static_cast<double>(rng.below(13)) - 9.0);
  return rng.below(2) == 0 ? magnitude : -magnitude;
}

/// A packing of `n` spheres with awkward values, species "L" and "S" in random order, ids
/// shuffled away from 1..N.
inline Packing random_packing(std::uint64_t seed, std::size_t n) {
  Rng rng(seed);
  Packing p;
  for (std::size_t i = 0; i < n; ++i) {
    const auto s = static_cast<std::uint16_t>(rng.below(2));
    p.add(Vec3(awkward_double(rng), awkward_double(rng), awkward_double(rng)),
          std::abs(awkward_double(rng)) + 1e-12, s);
    p.id.back() = static_cast<std::int64_t>(1000 * i + rng.below(1000));
  }
  // Names in order of first appearance, as the CSV reader gives them.
  if (n > 0 && p.species[0] == 1) {
    for (auto& s : p.species) s = static_cast<std::uint16_t>(1 - s);
  }
  p.species_names = {"L", "S"};
  if (std::all_of(p.species.begin(), p.species.end(), [](auto s) { return s == 0; }))
    p.species_names = {"L"};
  return p;
}

}  // namespace beadpack::test
