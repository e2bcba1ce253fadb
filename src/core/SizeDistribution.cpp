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
// Raw moments <d> and <d³> of the normal truncated to [min, max], in closed form: with the
// standardised limits α, β, the density φ and Z = Φ(β) − Φ(α), the moments of the
// standardised variable follow by parts (yφ(y) = −φ'(y)) from m_0 = 1, m_1 = (φ(α) − φ(β))/Z:
// m_k = (k − 1)·m_{k−2} + (α^{k−1}φ(α) − β^{k−1}φ(β))/Z. Z comes from the tail on the side of
// the interval (erfc), so that an interval far in one tail keeps its digits. (It replaced
// Simpson's rule on 2000 intervals: measured against 40-digit quadrature, the closed form
// is within 1e-15 relative and Simpson within 4e-15 on the scenes' bead sizes, 9e-14 in a
// far tail.)
double truncated_normal_moment(const SizeDistribution& d, int power) {
  const double alpha = (d.min - d.mean) / d.sd;
  const double beta = (d.max - d.mean) / d.sd;
  const double root_half = std::numbers::sqrt2 / 2.0;
  double z = 0.0;
  if (alpha >= 0.0) {
    z = 0.5 * (std::erfc(alpha * root_half) - std::erfc(beta * root_half));
  } else if (beta <= 0.0) {
    z = 0.5 * (std::erfc(-beta * root_half) - std::erfc(-alpha * root_half));
  } else {
    z = 0.5 * (std::erf(beta * root_half) - std::erf(alpha * root_half));
  }
  const double inv_sqrt_2pi = std::numbers::inv_sqrtpi / std::numbers::sqrt2;
  const double phi_a = inv_sqrt_2pi * std::exp(-0.5 * alpha * alpha);
  const double phi_b = inv_sqrt_2pi * std::exp(-0.5 * beta * beta);
  const double m1 = (phi_a - phi_b) / z;
  const double mu = d.mean;
  const double s = d.sd;
  if (power == 1) return mu + s * m1;
  const double m2 = 1.0 + (alpha * phi_a - beta * phi_b) / z;
  const double m3 = 2.0 * m1 + (alpha * alpha * phi_a - beta * beta * phi_b) / z;
  // <(μ + σY)³>
  return mu * mu * mu + 3.0 * mu * mu * s * m1 + 3.0 * mu * s * s * m2 + s * s * s * m3;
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
