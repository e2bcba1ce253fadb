// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Drop-and-roll geometry (Visscher & Bolsterli 1972, doi:10.1038/239504a0; Jodrey & Tory 1979,
// doi:10.1177/003754977903200102): intersections of centre spheres, planes and the cylinder.
#include "geometry/RestPosition.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/RestRoots.hpp"

namespace beadpack {

namespace {

constexpr double pi = std::numbers::pi;

double wrap_angle(double phi) {
  while (phi > pi) phi -= 2.0 * pi;
  while (phi <= -pi) phi += 2.0 * pi;
  return phi;
}

// An orthonormal frame for a circle of the given axis: e1 horizontal, e2.z >= 0.
void circle_frame(Circle& c) {
  Vec3 e1 = c.axis.cross(Vec3::UnitZ());
  if (e1.norm() < 1e-12) {
    e1 = Vec3::UnitX();  // horizontal circle (vertical axis): any horizontal e1 will do
  }
  e1.normalize();
  Vec3 e2 = c.axis.cross(e1);
  if (e2.z() < 0.0) e2 = -e2;
  c.e1 = e1;
  c.e2 = e2.normalized();
}

template <std::size_t N>
std::optional<Vec3> nearest(const Circle& circle, const std::array<double, N>& phi, int count,
                            const Vec3& hint) {
  std::optional<Vec3> best;
  for (int k = 0; k < count; ++k) {
    const Vec3 p = circle.at(phi[static_cast<std::size_t>(k)]);
    if (!best || (p - hint).squaredNorm() < (*best - hint).squaredNorm()) best = p;
  }
  return best;
}

}  // namespace

Vec3 Circle::at(double phi) const {
  return centre + radius * (std::cos(phi) * e1 + std::sin(phi) * e2);
}

double Circle::angle_of(const Vec3& p) const {
  const Vec3 d = p - centre;
  return std::atan2(d.dot(e2), d.dot(e1));
}

int solve_cos_sin(double a, double b, double c, std::array<double, 2>& roots) {
  const double m = std::hypot(a, b);
  if (!(m > 0.0)) return 0;
  double q = c / m;
  // A root that round-off pushed just past tangency is still the tangent point.
  if (q > 1.0 + 1e-13 || q < -1.0 - 1e-13) return 0;
  q = std::clamp(q, -1.0, 1.0);
  const double alpha = std::atan2(b, a);  // a cos φ + b sin φ = m cos(φ − α)
  const double delta = std::acos(q);
  roots[0] = wrap_angle(alpha - delta);
  if (delta == 0.0) return 1;
  roots[1] = wrap_angle(alpha + delta);
  return 2;
}

std::optional<Circle> sphere_sphere_circle(const CentreSphere& a, const CentreSphere& b) {
  const Vec3 ab = b.c - a.c;
  const double d = ab.norm();
  if (!(d > 0.0)) return std::nullopt;
  Circle c;
  c.axis = ab / d;
  const double x = (d * d + a.R * a.R - b.R * b.R) / (2.0 * d);
  double rho2 = a.R * a.R - x * x;
  if (rho2 < -1e-12 * a.R * a.R) return std::nullopt;
  c.centre = a.c + x * c.axis;
  c.radius = std::sqrt(std::max(0.0, rho2));
  circle_frame(c);
  return c;
}

std::optional<Circle> sphere_plane_circle(const CentreSphere& a, const CentrePlane& plane) {
  const double dist = plane.n.dot(a.c) - plane.offset;
  const double rho2 = a.R * a.R - dist * dist;
  if (rho2 < -1e-12 * a.R * a.R) return std::nullopt;
  Circle c;
  c.axis = plane.n;
  c.centre = a.c - dist * plane.n;
  c.radius = std::sqrt(std::max(0.0, rho2));
  circle_frame(c);
  return c;
}

std::optional<double> drop_height(double x, double y, const CentreSphere& a) {
  const double h2 = (x - a.c.x()) * (x - a.c.x()) + (y - a.c.y()) * (y - a.c.y());
  if (h2 > a.R * a.R) return std::nullopt;
  return a.c.z() + std::sqrt(a.R * a.R - h2);
}

int circle_meets_sphere(const Circle& circle, const CentreSphere& s, std::array<double, 2>& phi) {
  // |centre − c + ρ(cos e1 + sin e2)|² = R²  ⇔  2ρ(w·e1 cos + w·e2 sin) = R² − |w|² − ρ².
  const Vec3 w = circle.centre - s.c;
  const double rho = circle.radius;
  return solve_cos_sin(2.0 * rho * w.dot(circle.e1), 2.0 * rho * w.dot(circle.e2),
                       s.R * s.R - w.squaredNorm() - rho * rho, phi);
}

int circle_meets_plane(const Circle& circle, const CentrePlane& plane, std::array<double, 2>& phi) {
  const double rho = circle.radius;
  return solve_cos_sin(rho * plane.n.dot(circle.e1), rho * plane.n.dot(circle.e2),
                       plane.offset - plane.n.dot(circle.centre), phi);
}

int circle_meets_cylinder(const Circle& circle, double W, std::array<double, 4>& phi) {
  // x² + y² − W² along the circle is a trigonometric polynomial of degree 2,
  // f(φ) = a0 + a1 cos φ + b1 sin φ + a2 cos 2φ + b2 sin 2φ (scaled by 1/W to read as a length).
  const double rho = circle.radius;
  const double mx = circle.centre.x(), my = circle.centre.y();
  const double e1x = circle.e1.x(), e1y = circle.e1.y(), e2x = circle.e2.x(), e2y = circle.e2.y();
  const double e11 = e1x * e1x + e1y * e1y, e22 = e2x * e2x + e2y * e2y,
               e12 = e1x * e2x + e1y * e2y;
  const double a0 = (mx * mx + my * my + 0.5 * rho * rho * (e11 + e22) - W * W) / W;
  const double a1 = 2.0 * rho * (mx * e1x + my * e1y) / W;
  const double b1 = 2.0 * rho * (mx * e2x + my * e2y) / W;
  const double a2 = 0.5 * rho * rho * (e11 - e22) / W;
  const double b2 = rho * rho * e12 / W;
  // No root when f keeps one sign: the circle stays inside (or outside) the cylinder.
  const double swing = std::hypot(a1, b1) + std::hypot(a2, b2);
  if (a0 + swing < 0.0 || a0 - swing > 0.0) return 0;
  const auto f = [&](double t) {
    const double c = std::cos(t), s = std::sin(t);
    return a0 + a1 * c + b1 * s + a2 * (c * c - s * s) + b2 * (2.0 * s * c);
  };
  // ≤ 4 roots and ≤ 4 extrema: 64 samples isolate every sign change, and an extremum between
  // samples that dips through zero (two close roots) is caught by refining each sampled
  // local extremum. The samples' cosines come from one rotation recurrence (no libm calls).
  constexpr int n = 64;
  std::array<double, n + 1> t{};
  std::array<double, n + 1> v{};
  const double step = 2.0 * pi / n;
  const double cs = std::cos(step), sn = std::sin(step);
  double c = -1.0, s = 0.0;  // φ = −π
  for (int i = 0; i <= n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    t[ui] = -pi + step * i;
    v[ui] = a0 + a1 * c + b1 * s + a2 * (c * c - s * s) + b2 * (2.0 * s * c);
    const double c_next = c * cs - s * sn;
    s = s * cs + c * sn;
    c = c_next;
  }
  int count = 0;
  const auto push = [&](double root) {
    root = wrap_angle(root);
    for (int k = 0; k < count; ++k) {
      if (std::abs(wrap_angle(root - phi[static_cast<std::size_t>(k)])) < 1e-12) return;
    }
    if (count < 4) phi[static_cast<std::size_t>(count++)] = root;
  };
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (v[ui] == 0.0) push(t[ui]);
    if ((v[ui] > 0.0) != (v[ui + 1] > 0.0) && v[ui + 1] != 0.0) {
      push(bisect_sign_change(f, t[ui], t[ui + 1], v[ui]));
    }
  }
  // Hidden pairs of roots: a sampled extremum whose sign differs from the true extremum's.
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const auto prev = static_cast<std::size_t>((i + n - 1) % n);
    const bool is_min = v[ui] <= v[prev] && v[ui] <= v[ui + 1];
    const bool is_max = v[ui] >= v[prev] && v[ui] >= v[ui + 1];
    if (!is_min && !is_max) continue;
    const double lo = t[ui] - step;
    const double hi = t[ui + 1];
    const double te = golden_extremum(f, lo, hi, is_min);
    const double fe = f(te);
    if ((fe > 0.0) == (v[ui] > 0.0) || fe == 0.0) {
      if (std::abs(fe) < 1e-15 * W) push(te);  // a tangency
      continue;
    }
    push(bisect_sign_change(f, lo, te, f(lo)));
    push(bisect_sign_change(f, te, hi, fe));
  }
  std::sort(phi.begin(), phi.begin() + count);
  return count;
}

std::optional<Vec3> rest_on_three_spheres(const CentreSphere& a, const CentreSphere& b,
                                          const CentreSphere& c, const Vec3& hint) {
  const auto circle = sphere_sphere_circle(a, b);
  if (!circle) return std::nullopt;
  std::array<double, 2> phi{};
  return nearest(*circle, phi, circle_meets_sphere(*circle, c, phi), hint);
}

std::optional<Vec3> rest_on_two_spheres_and_plane(const CentreSphere& a, const CentreSphere& b,
                                                  const CentrePlane& plane, const Vec3& hint) {
  const auto circle = sphere_sphere_circle(a, b);
  if (!circle) return std::nullopt;
  std::array<double, 2> phi{};
  return nearest(*circle, phi, circle_meets_plane(*circle, plane, phi), hint);
}

std::optional<Vec3> rest_on_sphere_and_two_planes(const CentreSphere& a, const CentrePlane& p,
                                                  const CentrePlane& q, const Vec3& hint) {
  const auto circle = sphere_plane_circle(a, p);
  if (!circle) return std::nullopt;
  std::array<double, 2> phi{};
  return nearest(*circle, phi, circle_meets_plane(*circle, q, phi), hint);
}

std::optional<Vec3> rest_on_two_spheres_and_cylinder(const CentreSphere& a, const CentreSphere& b,
                                                     double W, const Vec3& hint) {
  const auto circle = sphere_sphere_circle(a, b);
  if (!circle) return std::nullopt;
  std::array<double, 4> phi{};
  return nearest(*circle, phi, circle_meets_cylinder(*circle, W, phi), hint);
}

std::optional<Vec3> rest_on_sphere_plane_cylinder(const CentreSphere& a, const CentrePlane& plane,
                                                  double W, const Vec3& hint) {
  const auto circle = sphere_plane_circle(a, plane);
  if (!circle) return std::nullopt;
  std::array<double, 4> phi{};
  return nearest(*circle, phi, circle_meets_cylinder(*circle, W, phi), hint);
}

}  // namespace beadpack
