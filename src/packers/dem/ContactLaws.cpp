// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Restitution → damping, contact durations and stiffest modes of the normal laws (see
// ContactLaws.hpp). The Hertz mapping solves the dimensionless damped impact of Tsuji et al.
// 1992 (doi:10.1016/0032-5910(92)88030-L); its undamped duration: Johnson, Contact Mechanics
// (1985) §11.4, t_c = 3.218 (m*/K)^{2/5} v^{−1/5}.
#include "packers/dem/ContactLaws.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace beadpack::dem {

namespace {

// x'' = −x^{3/2} − η x^{1/4} x' (x clamped at 0 inside the stages, where the law has no force).
inline double accel(double x, double v, double eta) {
  const double xp = std::max(x, 0.0);
  const double q = std::sqrt(std::sqrt(xp));  // x^{1/4}
  return -xp * q * q - eta * q * v;
}

}  // namespace

HertzImpact hertz_impact(double eta) {
  // RK4 at a step of 1/4000 of the undamped duration (3.218): the restitution is accurate to
  // ~1e-7 (checked against the undamped closed form and by halving the step).
  const double h = 3.218 / 4000.0;
  double x = 0.0;
  double v = 1.0;
  double t = 0.0;
  for (int step = 0; step < 400000; ++step) {
    const double k1x = v, k1v = accel(x, v, eta);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v, eta);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v, eta);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v, eta);
    const double xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (xn <= 0.0 && step > 0) {
      // The contact ends where x returns to 0: interpolate within the last step (a cubic
      // Hermite in x; its error is far below the tolerance the tests ask).
      double lo = 0.0, hi = 1.0;
      for (int it = 0; it < 60; ++it) {
        const double s = 0.5 * (lo + hi);
        const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
        const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
        const double xs = h00 * x + h10 * h * v + h01 * xn + h11 * h * vn;
        (xs > 0.0 ? lo : hi) = s;
      }
      const double s = 0.5 * (lo + hi);
      return {-(v + s * (vn - v)), t + s * h};
    }
    x = xn;
    v = vn;
    t += h;
  }
  throw std::logic_error("hertz_impact: the contact did not end");
}

double hertz_damping_for(double restitution) {
  if (!(restitution > 0.0) || restitution > 1.0) {
    throw std::invalid_argument("hertz_damping_for: restitution must be in (0, 1]");
  }
  if (restitution == 1.0) return 0.0;
  // e(η) decreases monotonically; bracket, then bisect to 1e-10.
  double lo = 0.0;
  double hi = 1.0;
  while (hertz_impact(hi).restitution > restitution) hi *= 2.0;
  for (int it = 0; it < 40 && hi - lo > 1e-10; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hertz_impact(mid).restitution > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double HertzNormal::contact_duration(double m_eff, double r_eff, double speed) const {
  const double k = 4.0 / 3.0 * p.y_eff * std::sqrt(r_eff);
  const double tau = hertz_impact(p.eta).duration;
  return tau * std::pow(m_eff / k, 0.4) * std::pow(speed, -0.2);
}

DimensionlessModes HertzNormal::modes() const {
  const double peak = std::pow(1.25, 0.4);  // undamped peak overlap
  const double nu = p.poisson_ratio;
  return {std::sqrt(1.5 * std::sqrt(peak)),  // tangent stiffness 3/2 K δ^{1/2}
          2.0 * (1.0 - nu) / (2.0 - nu),     // Mindlin 8G*a over 2Y*a
          hertz_impact(p.eta).duration};
}

double LinearNormal::contact_duration(double m_eff, double /*r_eff*/, double /*speed*/) const {
  const double omega = std::sqrt(p.k_n / m_eff);
  return std::numbers::pi / (omega * std::sqrt(1.0 - p.xi * p.xi));
}

DimensionlessModes LinearNormal::modes() const {
  return {1.0, kt_ratio, std::numbers::pi / std::sqrt(1.0 - p.xi * p.xi)};
}

double linear_damping_ratio(double restitution) {
  if (!(restitution > 0.0) || restitution > 1.0) {
    throw std::invalid_argument("linear_damping_ratio: restitution must be in (0, 1]");
  }
  const double l = std::log(restitution);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

}  // namespace beadpack::dem
