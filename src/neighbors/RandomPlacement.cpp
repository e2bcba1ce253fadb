// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "neighbors/RandomPlacement.hpp"

#include <cmath>
#include <numbers>

namespace beadpack {

PlacementRegion PlacementRegion::of(const Container& container, const Domain& box, Disc disc) {
  PlacementRegion region;
  region.box = box;
  if (container.is_cylinder()) region.cylinder_radius = container.radius();
  region.disc = disc;
  return region;
}

std::optional<Vec3> random_centre(const PlacementRegion& region, double radius, Rng& rng,
                                  int axes) {
  Vec3 c = Vec3::Zero();
  int first = 0;
  const bool polar = region.cylinder_radius && region.disc == PlacementRegion::Disc::Polar;
  if (polar) {
    const double rho = (*region.cylinder_radius - radius) * std::sqrt(rng.uniform());
    const double phi = 2.0 * std::numbers::pi * rng.uniform();
    c.x() = rho * std::cos(phi);
    c.y() = rho * std::sin(phi);
    first = 2;
  }
  const Domain& box = region.box;
  for (int a = first; a < axes; ++a) {
    // A periodic axis is drawn whole; a walled one keeps the sphere clear of both walls.
    const double inset = box.periodic[static_cast<std::size_t>(a)] ? 0.0 : radius;
    c[a] = rng.uniform(box.lower[a] + inset, box.upper[a] - inset);
  }
  if (region.cylinder_radius && !polar) {
    const double w = *region.cylinder_radius - radius;
    if (c.x() * c.x() + c.y() * c.y() > w * w) return std::nullopt;
  }
  return c;
}

std::optional<Vec3> random_clear_centre(const PlacementRegion& region, double radius, int attempts,
                                        Rng& rng, const CellGrid& grid, const std::vector<Vec3>& x,
                                        const std::vector<double>& r) {
  const Domain& domain = grid.domain();
  for (int attempt = 0; attempt < attempts; ++attempt) {
    const std::optional<Vec3> c = random_centre(region, radius, rng);
    if (!c) continue;
    bool clear = true;
    grid.for_each_candidate(*c, radius, 0.0, [&](std::uint32_t j) {
      if (!clear) return;
      const double reach = radius + r[j];
      if (domain.minimum_image(x[j] - *c).squaredNorm() < reach * reach) clear = false;
    });
    if (clear) return c;
  }
  return std::nullopt;
}

}  // namespace beadpack
