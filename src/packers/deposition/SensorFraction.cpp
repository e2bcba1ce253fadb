// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "packers/deposition/SensorFraction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace beadpack {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double inf = std::numeric_limits<double>::infinity();

// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n).
template <int N>
struct GaussLegendre {
  std::array<double, N> x{};
  std::array<double, N> w{};
  GaussLegendre() {
    for (int i = 0; i < N; ++i) {
      double t = std::cos(pi * (i + 0.75) / (N + 0.5));
      double dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = t;
        for (int k = 2; k <= N; ++k) {
          const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = N * (t * p1 - p0) / (t * t - 1.0);
        const double step = p1 / dp;
        t -= step;
        if (std::abs(step) < 1e-16) break;
      }
      x[static_cast<std::size_t>(i)] = t;
      w[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - t * t) * dp * dp);
    }
  }
};

// ∫ sqrt(ρ² − u²) du.
double chord_integral(double u, double rho) {
  u = std::clamp(u, -rho, rho);
  return 0.5 * (u * std::sqrt(std::max(0.0, rho * rho - u * u)) + rho * rho * std::asin(u / rho));
}

// Area of the disc (centre (cx, cy), radius ρ) inside [x0, x1] × [y0, y1] (bounds may be ±∞).
double disc_rectangle_area(double cx, double cy, double rho, double x0, double x1, double y0, double y1) {
  const double a = std::max(x0 - cx, -rho);
  const double b = std::min(x1 - cx, rho);
  if (!(b > a)) return 0.0;
  const double ylo = y0 - cy;
  const double yhi = y1 - cy;
  // Breakpoints where the chord's ends cross y = ylo or y = yhi.
  std::array<double, 6> u{a, b, 0, 0, 0, 0};
  int n = 2;
  for (double yb : {ylo, yhi}) {
    if (std::abs(yb) < rho) {
      const double xb = std::sqrt(rho * rho - yb * yb);
      for (double v : {-xb, xb}) {
        if (v > a && v < b) u[static_cast<std::size_t>(n++)] = v;
      }
    }
  }
  std::sort(u.begin(), u.begin() + n);
  double area = 0.0;
  for (int k = 0; k + 1 < n; ++k) {
    const double lo = u[static_cast<std::size_t>(k)];
    const double hi = u[static_cast<std::size_t>(k + 1)];
    if (!(hi > lo)) continue;
    const double mid = 0.5 * (lo + hi);
    const double c = std::sqrt(std::max(0.0, rho * rho - mid * mid));
    // On this piece each end of the y-range is either the chord's end or the rectangle's.
    const bool top_is_chord = c < yhi;
    const bool bottom_is_chord = -c > ylo;
    if (!(std::min(c, yhi) > std::max(-c, ylo))) continue;
    const double chord = chord_integral(hi, rho) - chord_integral(lo, rho);
    area += (top_is_chord ? chord : yhi * (hi - lo)) - (bottom_is_chord ? -chord : ylo * (hi - lo));
  }
  return area;
}

// Area of the disc (radius ρ, centre at distance d from the axis) inside the disc of radius R.
double disc_disc_area(double rho, double d, double R) {
  if (d + rho <= R) return pi * rho * rho;
  if (d >= rho + R) return 0.0;
  if (d + R <= rho) return pi * R * R;
  const double a1 = std::acos(std::clamp((d * d + rho * rho - R * R) / (2.0 * d * rho), -1.0, 1.0));
  const double a2 = std::acos(std::clamp((d * d + R * R - rho * rho) / (2.0 * d * R), -1.0, 1.0));
  const double k = 0.5 * std::sqrt(std::max(0.0, (-d + rho + R) * (d + rho - R) * (d - rho + R) * (d + rho + R)));
  return rho * rho * a1 + R * R * a2 - k;
}

}  // namespace

double sphere_slab_volume(const Vec3& centre, double radius, double z_lo, double z_hi) {
  const double a = std::clamp(z_lo - centre.z(), -radius, radius);
  const double b = std::clamp(z_hi - centre.z(), -radius, radius);
  if (!(b > a)) return 0.0;
  // ∫ π (r² − u²) du.
  const auto F = [&](double u) { return pi * (radius * radius * u - u * u * u / 3.0); };
  return F(b) - F(a);
}

SensorFraction sensor_fraction(const Packing& packing, const AnalysisSettings::SensorInset& inset) {
  SensorFraction out;
  const Container& c = packing.container;
  if (packing.size() == 0) return out;
  const double dmax = 2.0 * packing.max_radius();

  // Bed top: mean over columns of the highest top.
  const Vec3 lo = c.lower();
  const Vec3 hi = c.upper();
  const double edge = 2.0 * dmax;
  const int nx = std::max(1, static_cast<int>(std::floor((hi.x() - lo.x()) / edge)));
  const int ny = std::max(1, static_cast<int>(std::floor((hi.y() - lo.y()) / edge)));
  std::vector<double> top(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), -inf);
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const Vec3& x = packing.x[i];
    const int ix = std::clamp(static_cast<int>((x.x() - lo.x()) / (hi.x() - lo.x()) * nx), 0, nx - 1);
    const int iy = std::clamp(static_cast<int>((x.y() - lo.y()) / (hi.y() - lo.y()) * ny), 0, ny - 1);
    double& t = top[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(ix)];
    t = std::max(t, x.z() + packing.r[i]);
  }
  double sum = 0.0;
  int used = 0;
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const double t = top[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(ix)];
      if (!std::isfinite(t)) continue;
      if (c.is_cylinder()) {
        // Only columns wholly inside the vessel: the wall rim is lower.
        const double cx = lo.x() + (ix + 0.5) * (hi.x() - lo.x()) / nx;
        const double cy = lo.y() + (iy + 0.5) * (hi.y() - lo.y()) / ny;
        if (std::hypot(cx, cy) + edge > c.radius()) continue;
      }
      sum += t;
      ++used;
    }
  }
  if (used == 0) {
    for (double t : top) {
      if (std::isfinite(t)) {
        sum += t;
        ++used;
      }
    }
  }
  out.bed_top = sum / used;
  out.z_lo = inset.base * dmax;
  out.z_hi = out.bed_top - inset.top * dmax;

  // Cross-section of the region.
  const double R_in = c.radius() - inset.wall * dmax;
  std::array<double, 4> box{-inf, inf, -inf, inf};
  if (!c.is_cylinder()) {
    for (int a = 0; a < 2; ++a) {
      if (c.periodic[static_cast<std::size_t>(a)]) continue;
      box[static_cast<std::size_t>(2 * a)] = inset.wall * dmax;
      box[static_cast<std::size_t>(2 * a + 1)] = c.size[a] - inset.wall * dmax;
    }
  }
  const double area = c.is_cylinder() ? pi * R_in * R_in
                                      : (c.periodic[0] ? c.size.x() : box[1] - box[0]) *
                                            (c.periodic[1] ? c.size.y() : box[3] - box[2]);
  const bool empty = !(out.z_hi > out.z_lo) || (c.is_cylinder() ? !(R_in > 0.0) : !(area > 0.0));
  if (empty) {
    out.global = true;
    out.z_lo = 0.0;
    out.z_hi = out.bed_top;
    out.phi = packing.solid_volume() / c.volume_below(out.bed_top);
    return out;
  }

  static const GaussLegendre<32> gl;
  double solid = 0.0;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const Vec3& x = packing.x[i];
    const double r = packing.r[i];
    if (x.z() + r <= out.z_lo || x.z() - r >= out.z_hi) continue;
    bool inside = false;
    bool outside = false;
    double d = 0.0;
    if (c.is_cylinder()) {
      d = std::hypot(x.x(), x.y());
      inside = d + r <= R_in;
      outside = d - r >= R_in;
    } else {
      inside = x.x() - r >= box[0] && x.x() + r <= box[1] && x.y() - r >= box[2] && x.y() + r <= box[3];
      outside = x.x() + r <= box[0] || x.x() - r >= box[1] || x.y() + r <= box[2] || x.y() - r >= box[3];
    }
    if (outside) continue;
    if (inside) {
      solid += sphere_slab_volume(x, r, out.z_lo, out.z_hi);
      continue;
    }
    // z = x.z + r sin t: the slice area is smooth in t, so the quadrature converges fast.
    const double t0 = std::asin(std::clamp((out.z_lo - x.z()) / r, -1.0, 1.0));
    const double t1 = std::asin(std::clamp((out.z_hi - x.z()) / r, -1.0, 1.0));
    double v = 0.0;
    for (std::size_t k = 0; k < gl.x.size(); ++k) {
      const double t = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * gl.x[k];
      const double rho = r * std::cos(t);
      const double slice = c.is_cylinder() ? disc_disc_area(rho, d, R_in)
                                           : disc_rectangle_area(x.x(), x.y(), rho, box[0], box[1], box[2], box[3]);
      v += gl.w[k] * slice * r * std::cos(t);
    }
    solid += 0.5 * (t1 - t0) * v;
  }
  out.phi = solid / (area * (out.z_hi - out.z_lo));
  return out;
}

}  // namespace beadpack
