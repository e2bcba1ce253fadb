// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "packers/deposition/SensorFraction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "geometry/SphereVolumes.hpp"

namespace beadpack {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double pi = std::numbers::pi;
}  // namespace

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
    const int ix =
        std::clamp(static_cast<int>((x.x() - lo.x()) / (hi.x() - lo.x()) * nx), 0, nx - 1);
    const int iy =
        std::clamp(static_cast<int>((x.y() - lo.y()) / (hi.y() - lo.y()) * ny), 0, ny - 1);
    double& t = top[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) +
                    static_cast<std::size_t>(ix)];
    t = std::max(t, x.z() + packing.r[i]);
  }
  double sum = 0.0;
  int used = 0;
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const double t = top[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) +
                           static_cast<std::size_t>(ix)];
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

  // Exact sphere ∩ region volumes (geometry/SphereVolumes); only spheres reaching into the
  // region's height range are cut.
  const Vec3 box_lo(box[0], box[2], out.z_lo);
  const Vec3 box_hi(box[1], box[3], out.z_hi);
  double solid = 0.0;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const Vec3& x = packing.x[i];
    const double r = packing.r[i];
    if (x.z() + r <= out.z_lo || x.z() - r >= out.z_hi) continue;
    solid += c.is_cylinder() ? sphere_cylinder_volume(x, r, R_in, out.z_lo, out.z_hi)
                             : sphere_box_volume(x, r, box_lo, box_hi);
  }
  out.phi = solid / (area * (out.z_hi - out.z_lo));
  return out;
}

}  // namespace beadpack
