// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <span>
#include <vector>

// The one adaptor to the GNU Scientific Library: every GSL call of beadpack is in Gsl.cpp, so
// the rest of stats/ (and everything above it) sees plain C++ and GSL stays a private link
// dependency of beadpack_stats. GSL's error handler is switched off once, here; domain
// errors are checked before the call instead.
namespace beadpack::stats::gsl {

/// Arithmetic mean of `x` (n >= 1).
double mean(std::span<const double> x);
/// Sample standard deviation (divisor n − 1) of `x`; 0 when n < 2.
double sd(std::span<const double> x);
/// Quantile of sorted data by linear interpolation between order statistics (Hyndman & Fan
/// type 7, as R's default): position (n − 1)·p; p in [0, 1], n >= 1.
double quantile_sorted(std::span<const double> sorted, double p);
/// Student t upper tail P(T > t) for `nu` > 0 degrees of freedom (real nu allowed).
double t_upper_tail(double t, double nu);
/// Student t quantile: the t with P(T <= t) = p, p in (0, 1).
double t_quantile(double p, double nu);
/// Counts of `x` in `bins` equal bins over [lo, hi) (hi itself goes into the last bin;
/// values outside are not counted). lo < hi, bins >= 1.
std::vector<std::size_t> histogram_counts(std::span<const double> x, double lo, double hi,
                                          std::size_t bins);

}  // namespace beadpack::stats::gsl
