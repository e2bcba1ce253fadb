// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Slices and caps: elementary geometry. The integration scheme for spheres crossing a curved
// or a second boundary is described in SphereVolumes.hpp (compared there with Lamarche &
// Leroy, Comput. Phys. Commun. 59 (1990) 359, doi:10.1016/0010-4655(90)90184-3).
#include "geometry/SphereVolumes.hpp"

#include <algorithm>
#include <array>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <numbers>
#include <vector>

namespace beadpack {

namespace {

constexpr double pi = std::numbers::pi;

double clamp_unit(double v) { return std::clamp(v, -1.0, 1.0); }

// ∫ √(s² − x²) dx from −s to x (x in [−s, s]).
double chord_primitive(double x, double s) {
  const double w = std::sqrt(std::max(0.0, s * s - x * x));
  return 0.5 * (x * w + s * s * std::asin(clamp_unit(x / s))) + 0.25 * pi * s * s;
}

// Area of the disc of radius s centred at the origin inside the quadrant x ≤ a, y ≤ b.
double disc_quadrant_area(double s, double a, double b) {
  if (a <= -s || b <= -s) return 0.0;
  const double ac = std::min(a, s);
  if (b >= s) return 2.0 * chord_primitive(ac, s);
  // For |x| < xb the chord [−w, w] is cut at y = b; outside it the chord lies below b (b ≥ 0)
  // or misses the quadrant entirely (b < 0).
  const double xb = std::sqrt(std::max(0.0, s * s - b * b));
  auto cut_part = [&](double lo, double hi) {  // ∫ (b + w) dx over [lo, hi]
    return hi > lo ? b * (hi - lo) + chord_primitive(hi, s) - chord_primitive(lo, s) : 0.0;
  };
  if (b < 0.0) return cut_part(-xb, std::min(ac, xb));
  double area = 2.0 * chord_primitive(std::min(ac, -xb), s);
  area += cut_part(-xb, std::min(ac, xb));
  if (ac > xb) area += 2.0 * (chord_primitive(ac, s) - chord_primitive(xb, s));
  return area;
}

// Volume of the sphere (radius r, centre height 0) below the plane at height t.
double cap_below(double t, double r) {
  if (t <= -r) return 0.0;
  if (t >= r) return 4.0 / 3.0 * pi * r * r * r;
  return pi * (r + t) * (r + t) * (2.0 * r - t) / 3.0;
}

// Gauss–Legendre of order 24 from Boost.Math (nodes and weights computed once, on first use).
// It replaced a Newton iteration of our own: its weights are nearer the 40-digit ones (at most
// 1.1e-16 off, against 1.5e-16), and on the exact cases (a coaxial cut, a sphere on a box's
// edge or corner) its volumes err by at most 4e-16 relative, against 1e-15; the analysis
// figures moved by an ulp at most (the sensor φ of the quick ls and the 18 mm ls and dem
// packings of experiments/scripts/same_bits.sh).
using GaussLegendre = boost::math::quadrature::gauss<double, 24>;

// ∫ f over [a, b], split at `breaks`, each piece by Gauss–Legendre after z = a + (b − a)
// (3u² − 2u³): the substitution flattens both ends, so the half-integer powers that slice
// areas have at tangencies become smooth in u.
template <class F>
double integrate_pieces(F&& f, double a, double b, std::vector<double>& breaks) {
  breaks.push_back(a);
  breaks.push_back(b);
  std::sort(breaks.begin(), breaks.end());
  double total = 0.0;
  double lo = a;
  for (double next : breaks) {
    if (next <= lo) continue;
    if (next > b) next = b;
    const double len = next - lo;
    const double piece = GaussLegendre::integrate(
        [&](double u) { return 6.0 * u * (1.0 - u) * f(lo + len * u * u * (3.0 - 2.0 * u)); }, 0.0,
        1.0);
    total += piece * len;
    lo = next;
    if (lo >= b) break;
  }
  return total;
}

// Heights zc ± √(r² − D²) at which a slice of the sphere has radius D.
void add_slice_breaks(double zc, double r, double distance, std::vector<double>& breaks) {
  if (distance < r) {
    const double h = std::sqrt(r * r - distance * distance);
    breaks.push_back(zc - h);
    breaks.push_back(zc + h);
  }
}

}  // namespace

double disc_disc_area(double s, double big_r, double distance) {
  if (s <= 0.0 || big_r <= 0.0) return 0.0;
  const double d = std::abs(distance);
  if (d + s <= big_r) return pi * s * s;
  if (d + big_r <= s) return pi * big_r * big_r;
  if (d >= s + big_r) return 0.0;
  const double alpha = std::acos(clamp_unit((d * d + s * s - big_r * big_r) / (2.0 * d * s)));
  const double beta = std::acos(clamp_unit((d * d + big_r * big_r - s * s) / (2.0 * d * big_r)));
  // Two circular segments: r²(θ − sin θ cos θ) each, with half-angles alpha and beta.
  return s * s * (alpha - std::sin(alpha) * std::cos(alpha)) +
         big_r * big_r * (beta - std::sin(beta) * std::cos(beta));
}

double disc_rect_area(double cx, double cy, double s, double x0, double x1, double y0, double y1) {
  if (s <= 0.0 || x1 <= x0 || y1 <= y0) return 0.0;
  const double ax0 = x0 - cx;
  const double ax1 = x1 - cx;
  const double by0 = y0 - cy;
  const double by1 = y1 - cy;
  if (ax0 <= -s && ax1 >= s && by0 <= -s && by1 >= s) return pi * s * s;
  const double area = disc_quadrant_area(s, ax1, by1) - disc_quadrant_area(s, ax0, by1) -
                      disc_quadrant_area(s, ax1, by0) + disc_quadrant_area(s, ax0, by0);
  return std::clamp(area, 0.0, pi * s * s);
}

double sphere_slab_volume(double zc, double r, double z0, double z1) {
  if (z1 <= z0 || r <= 0.0) return 0.0;
  return std::max(0.0, cap_below(z1 - zc, r) - cap_below(z0 - zc, r));
}

double sphere_cylinder_volume(const Vec3& c, double r, double big_r, double z0, double z1) {
  const double lo = std::max(z0, c.z() - r);
  const double hi = std::min(z1, c.z() + r);
  if (hi <= lo || r <= 0.0 || big_r <= 0.0) return 0.0;
  const double d = std::hypot(c.x(), c.y());
  if (d + r <= big_r) return sphere_slab_volume(c.z(), r, z0, z1);
  if (d >= big_r + r) return 0.0;
  std::vector<double> breaks;
  breaks.reserve(8);
  add_slice_breaks(c.z(), r, std::abs(big_r - d), breaks);
  add_slice_breaks(c.z(), r, big_r + d, breaks);
  const double zc = c.z();
  const double r2 = r * r;
  return integrate_pieces(
      [&](double z) {
        const double t = z - zc;
        return disc_disc_area(std::sqrt(std::max(0.0, r2 - t * t)), big_r, d);
      },
      lo, hi, breaks);
}

double sphere_box_volume(const Vec3& c, double r, const Vec3& lo, const Vec3& hi) {
  if (r <= 0.0) return 0.0;
  int crossed = 0;
  int axis_crossed = 0;
  for (int a = 0; a < 3; ++a) {
    if (c[a] + r <= lo[a] || c[a] - r >= hi[a] || hi[a] <= lo[a]) return 0.0;
    if (c[a] - r < lo[a] || c[a] + r > hi[a]) {
      ++crossed;
      axis_crossed = a;
    }
  }
  if (crossed == 0) return 4.0 / 3.0 * pi * r * r * r;
  if (crossed == 1)
    return sphere_slab_volume(c[axis_crossed], r, lo[axis_crossed], hi[axis_crossed]);
  // Two or three faces: integrate along z over disc ∩ rectangle slices, split where a slice
  // touches a side line or passes a corner.
  std::vector<double> breaks;
  breaks.reserve(24);
  const std::array<double, 2> xs{lo.x(), hi.x()};
  const std::array<double, 2> ys{lo.y(), hi.y()};
  for (double x : xs)
    if (std::isfinite(x)) add_slice_breaks(c.z(), r, std::abs(x - c.x()), breaks);
  for (double y : ys)
    if (std::isfinite(y)) add_slice_breaks(c.z(), r, std::abs(y - c.y()), breaks);
  for (double x : xs)
    for (double y : ys)
      if (std::isfinite(x) && std::isfinite(y))
        add_slice_breaks(c.z(), r, std::hypot(x - c.x(), y - c.y()), breaks);
  const double z_lo = std::max(lo.z(), c.z() - r);
  const double z_hi = std::min(hi.z(), c.z() + r);
  const double r2 = r * r;
  return integrate_pieces(
      [&](double z) {
        const double t = z - c.z();
        return disc_rect_area(c.x(), c.y(), std::sqrt(std::max(0.0, r2 - t * t)), lo.x(), hi.x(),
                              lo.y(), hi.y());
      },
      z_lo, z_hi, breaks);
}

}  // namespace beadpack
