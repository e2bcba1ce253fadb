// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Root isolation along a drop-and-roll path where no closed form is worth having (paths on the
// cylinder wall: the gap is a smooth function with a few extrema). Used by geometry/RestPosition
// and packers/deposition; Visscher & Bolsterli 1972, doi:10.1038/239504a0.

#include <array>
#include <cmath>
#include <limits>

namespace beadpack {

/// A sign change of f on [lo, hi] (f(lo) = f_lo), bisected down to round-off of the parameter.
template <class F>
double bisect_sign_change(F&& f, double lo, double hi, double f_lo) {
  // Down to the last representable parameter: along a path that turns vertical the gap
  // changes much faster than the parameter, so a relative tolerance would not do.
  for (int it = 0; it < 1100; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    const double fm = f(mid);
    if ((fm > 0.0) == (f_lo > 0.0)) {
      lo = mid;
      f_lo = fm;
    } else {
      hi = mid;
    }
  }
  // The end on f_lo's side: a contact approached from the free side is reported within
  // round-off before it happens, never after (no overlap).
  return lo;
}

/// The extremum of f on [lo, hi] by golden-section search (the minimum when `minimum`).
// Kept instead of boost::math::tools::brent_find_minima (tried with digits/2 bits, the most
// a minimum's location can be resolved to): Brent stops at other points, and the roots
// bisected from them then change the bits of packings — measured, the 40000-sphere
// paper-binary-35mm-25 deposition (seed 3) had one sphere move by 3e-18 m in x and 7e-18 m in
// z (an ulp), the other 39999 identical. Deposition packings must stay bit-identical.
template <class F>
double golden_extremum(F&& f, double lo, double hi, bool minimum) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo, b = hi;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < 120 && b - a > 1e-14 * (1.0 + std::abs(a)); ++it) {
    const bool left = minimum ? fc < fd : fc > fd;
    if (left) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

/// Sample points of a path parameter s ∈ [0, s_end] for `first_gap_zero`: dense at both ends
/// (a contact right after the start, and the end of curves on the cylinder that turn
/// vertical), the first interval tiny.
inline constexpr int gap_samples = 34;
inline std::array<double, gap_samples> gap_sample_points(double s_end) {
  std::array<double, gap_samples> s{};
  s[0] = 0.0;
  s[1] = 1e-7 * s_end;
  constexpr int n = gap_samples - 2;
  for (int k = 1; k <= n; ++k) {
    const double u = static_cast<double>(k) / n;
    s[static_cast<std::size_t>(k + 1)] = s_end * (0.5 - 0.5 * std::cos(std::acos(-1.0) * u));
  }
  return s;
}

/// The first s where the gap g(s) (> 0: clear) reaches 0, or +∞, from its values `v` at the
/// samples `s` (gap_sample_points): a sign change is bisected, and a sampled local minimum is
/// refined so that a gap that dips below zero between two samples is not missed. With
/// `touching_at_start` the object touches at s = 0 and the path moves off it: the first,
/// tiny interval is not a contact.
template <class G>
double first_gap_zero(G&& g, const std::array<double, gap_samples>& s,
                      const std::array<double, gap_samples>& v, bool touching_at_start) {
  if (!touching_at_start && v[0] <= 0.0) return 0.0;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (touching_at_start && i == 0) continue;
    if (v[i] > 0.0 && v[i + 1] <= 0.0) return bisect_sign_change(g, s[i], s[i + 1], v[i]);
    if (i >= 1 && v[i] > 0.0 && v[i] < v[i - 1] && v[i] <= v[i + 1]) {
      const double m = golden_extremum(g, s[i - 1], s[i + 1], true);
      if (g(m) <= 0.0) return bisect_sign_change(g, s[i - 1], m, v[i - 1]);
    }
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace beadpack
