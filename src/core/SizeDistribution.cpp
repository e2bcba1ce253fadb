// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "core/SizeDistribution.hpp"

#include <cmath>
#include <numbers>

namespace beadpack {

SizeDistribution SizeDistribution::fixed(double diameter) {
  SizeDistribution d;
  d.kind = Kind::Fixed;
  d.value = diameter;
  return d;
}

SizeDistribution SizeDistribution::uniform(double min, double max) {
  SizeDistribution d;
  d.kind = Kind::Uniform;
  d.min = min;
  d.max = max;
  return d;
}

SizeDistribution SizeDistribution::normal(double mean, double sd, double min, double max) {
  SizeDistribution d;
  d.kind = Kind::Normal;
  d.mean = mean;
  d.sd = sd;
  d.min = min;
  d.max = max;
  return d;
}

double SizeDistribution::sample(Rng& rng) const {
  switch (kind) {
    case Kind::Fixed:
      return value;
    case Kind::Uniform:
      return rng.uniform(min, max);
    case Kind::Normal:
      for (;;) {
        const double d = mean + sd * rng.normal();
        if (d >= min && d <= max) return d;
      }
  }
  return value;
}

double SizeDistribution::smallest() const { return kind == Kind::Fixed ? value : min; }
double SizeDistribution::largest() const { return kind == Kind::Fixed ? value : max; }

namespace {
// Moments of the truncated normal by Simpson's rule on [min, max]: smooth integrand, 2000
// intervals give ~1e-12 relative, far below any use of these figures (particle counts).
double truncated_normal_moment(const SizeDistribution& d, int power) {
  const int n = 2000;
  const double h = (d.max - d.min) / n;
  double weight_sum = 0.0;
  double moment_sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double x = d.min + i * h;
    const double z = (x - d.mean) / d.sd;
    const double w = std::exp(-0.5 * z * z) * ((i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0));
    weight_sum += w;
    moment_sum += w * std::pow(x, power);
  }
  return moment_sum / weight_sum;
}
}  // namespace

double SizeDistribution::mean_diameter() const {
  switch (kind) {
    case Kind::Fixed:
      return value;
    case Kind::Uniform:
      return 0.5 * (min + max);
    case Kind::Normal:
      return truncated_normal_moment(*this, 1);
  }
  return value;
}

double SizeDistribution::mean_volume() const {
  double d3 = 0.0;
  switch (kind) {
    case Kind::Fixed:
      d3 = value * value * value;
      break;
    case Kind::Uniform:
      d3 = (std::pow(max, 4) - std::pow(min, 4)) / (4.0 * (max - min));
      break;
    case Kind::Normal:
      d3 = truncated_normal_moment(*this, 3);
      break;
  }
  return std::numbers::pi / 6.0 * d3;
}

}  // namespace beadpack
