// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "geometry/Window.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace beadpack {

namespace {
// Area of a triangle from its sides by Kahan's ordering of Heron's formula, which stays
// accurate for needle-like triangles (a front that barely closes a gap). Sides sorted
// a ≥ b ≥ c; 0 when they do not form a triangle.
double triangle_area(double a, double b, double c) {
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);
  const double q = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return q > 0.0 ? 0.25 * std::sqrt(q) : 0.0;
}
}  // namespace

double window_radius(double r1, double r2, double distance, double rc) {
  const double a = r1 + rc;
  const double b = r2 + rc;
  if (!(distance > 0.0)) return std::min(r1, r2);
  // One sphere (with its front) inside the other: the whole smaller bead is open.
  if (distance <= std::abs(a - b)) return std::min(r1, r2);
  if (distance >= a + b) return 0.0;
  const double h = 2.0 * triangle_area(a, b, distance) / distance;
  return std::max(0.0, h - rc);
}

double window_max_gap(double r1, double r2, double rc) {
  const double a = r1 + rc;
  const double b = r2 + rc;
  return std::sqrt(a * a - rc * rc) + std::sqrt(b * b - rc * rc) - r1 - r2;
}

}  // namespace beadpack
