// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/Rng.hpp"
#include "neighbors/Domain.hpp"
#include "neighbors/RandomPlacement.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using Catch::Matchers::WithinAbs;

namespace {

Domain unit_box(std::array<bool, 3> periodic) {
  Domain d;
  d.lower = Vec3(-1.0, 0.0, 2.0);
  d.upper = Vec3(1.0, 3.0, 2.5);
  d.periodic = periodic;
  return d;
}

// Bit patterns, so that −0 and +0 or one ulp apart count as different.
bool same_bits(const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k) {
    if (std::bit_cast<std::uint64_t>(a[k]) != std::bit_cast<std::uint64_t>(b[k])) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("minimum image: the nearest image on periodic axes, ties to the even image",
          "[neighbors][domain]") {
  const Domain d = unit_box({true, true, false});  // periods 2 and 3; z walled
  const Vec3 image = d.minimum_image(Vec3(1.5, -2.0, 0.4));
  // 1.5 − 2 and −2 + 3 are exact in doubles; z is not periodic and stays.
  CHECK(image.x() == -0.5);
  CHECK(image.y() == 1.0);
  CHECK(image.z() == 0.4);
  // Exactly half a period: both images are as near; the formula rounds 0.5 to 0 (even).
  CHECK(d.minimum_image(Vec3(1.0, 1.5, 0.0)).x() == 1.0);
  CHECK(d.minimum_image(Vec3(3.0, 0.0, 0.0)).x() == -1.0);  // 1.5 periods: n = 2
  // The lane form (given 1/L) is the same computation, bit for bit.
  Rng rng(5);
  const Vec3 inverse = d.length().cwiseInverse();
  for (int k = 0; k < 1000; ++k) {
    const Vec3 sep(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    const Vec3 a = d.minimum_image(sep);
    REQUIRE(same_bits(a, d.minimum_image(sep, inverse)));
    // Nearest: within half a period on each periodic axis.
    REQUIRE(std::abs(a.x()) <= 1.0);
    REQUIRE(std::abs(a.y()) <= 1.5);
    REQUIRE(a.z() == sep.z());
  }
}

TEST_CASE("wrap brings a position into the primary cell by whole periods", "[neighbors][domain]") {
  const Domain d = unit_box({true, false, true});
  Rng rng(8);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 x(rng.uniform(-7, 7), rng.uniform(-7, 7), rng.uniform(-7, 7));
    const Vec3 w = d.wrap(x);
    const Vec3 shift = d.wrap_shift(x);
    REQUIRE(same_bits(w, Vec3(x.x() + shift.x(), x.y(), x.z() + shift.z())));
    REQUIRE(shift.y() == 0.0);  // not periodic: untouched
    REQUIRE(w.x() >= d.lower.x());
    REQUIRE(w.x() < d.upper.x());
    REQUIRE(w.z() >= d.lower.z());
    REQUIRE(w.z() < d.upper.z());
    // Whole periods: the shift over the period is an integer (exactly, up to the round-off
    // of the subtraction it came from).
    REQUIRE_THAT(shift.x() / 2.0, WithinAbs(std::round(shift.x() / 2.0), tol::round_off));
  }
}

TEST_CASE("random centres keep a sphere inside the box, whole periods on periodic axes",
          "[neighbors][placement]") {
  PlacementRegion region;
  region.box = unit_box({true, false, false});
  const double r = 0.1;
  Rng rng(13);
  double x_min = 1e300, x_max = -1e300;
  for (int k = 0; k < 20000; ++k) {
    const auto c = random_centre(region, r, rng);
    REQUIRE(c);  // a box never rejects
    x_min = std::min(x_min, c->x());
    x_max = std::max(x_max, c->x());
    REQUIRE(c->y() >= 0.0 + r);
    REQUIRE(c->y() <= 3.0 - r);
    REQUIRE(c->z() >= 2.0 + r);
    REQUIRE(c->z() <= 2.5 - r);
  }
  // The periodic axis is drawn whole: 20000 draws come within 1e-3 of both ends (the
  // chance that they do not is (1 − 1e-3/2)^20000 ≈ 5e-5 per end; the seed is fixed).
  CHECK(x_min < -1.0 + 1e-3);
  CHECK(x_max > 1.0 - 1e-3);
}

TEST_CASE("random centres in a cylinder: rejection draws x, y, z, polar ρ, φ, z",
          "[neighbors][placement]") {
  const double big_r = 1.0, r = 0.25, w = big_r - r;
  PlacementRegion region;
  region.box.lower = Vec3(-big_r, -big_r, 0.0);
  region.box.upper = Vec3(big_r, big_r, 1.0);
  region.cylinder_radius = big_r;

  SECTION("rejection: the draws of the bounding box, in order; outside the disc, none") {
    Rng a(3), b(3);
    int rejected = 0;
    const int n = 40000;
    for (int k = 0; k < n; ++k) {
      const auto c = random_centre(region, r, a);
      // One statement each: the order of a constructor's arguments is unspecified.
      const double x = b.uniform(-w, w);
      const double y = b.uniform(-w, w);
      const Vec3 expect(x, y, b.uniform(r, 1.0 - r));
      if (!c) {
        ++rejected;
        REQUIRE(expect.x() * expect.x() + expect.y() * expect.y() > w * w);
        continue;
      }
      REQUIRE(same_bits(*c, expect));
    }
    // The square's corners: a share 1 − π/4 is rejected; 4 standard errors of a binomial.
    const double p = 1.0 - std::numbers::pi / 4.0;
    CHECK_THAT(static_cast<double>(rejected) / n, WithinAbs(p, 4.0 * std::sqrt(p * (1 - p) / n)));
  }

  SECTION("two axes only: z is not drawn") {
    Rng a(4), b(4);
    for (int k = 0; k < 100; ++k) {
      const auto c = random_centre(region, r, a, 2);
      const double x = b.uniform(-w, w);
      const double y = b.uniform(-w, w);
      if (c) REQUIRE(same_bits(*c, Vec3(x, y, 0.0)));
    }
  }

  SECTION("polar: always inside, uniform over the disc") {
    region.disc = PlacementRegion::Disc::Polar;
    Rng a(6), b(6);
    double rho2 = 0.0;
    const int n = 40000;
    for (int k = 0; k < n; ++k) {
      const auto c = random_centre(region, r, a);
      REQUIRE(c);
      const double rho = w * std::sqrt(b.uniform());
      const double phi = 2.0 * std::numbers::pi * b.uniform();
      const double z = b.uniform(r, 1.0 - r);
      REQUIRE(same_bits(*c, Vec3(rho * std::cos(phi), rho * std::sin(phi), z)));
      rho2 += c->x() * c->x() + c->y() * c->y();
    }
    // Uniform over the disc: <ρ²> = w²/2, sd of ρ² = w²/√12; 4 standard errors.
    CHECK_THAT(rho2 / n, WithinAbs(0.5 * w * w, 4.0 * w * w / std::sqrt(12.0 * n)));
  }
}

TEST_CASE("random sequential addition places clear spheres and says when there is no room",
          "[neighbors][placement]") {
  PlacementRegion region;
  region.box = unit_box({true, true, false});  // 2 × 3 × 0.5, periodic in x and y
  const double r = 0.2;
  CellGrid grid(region.box, r, r, 0.0);
  std::vector<Vec3> x;
  std::vector<double> radius;
  Rng rng(17);
  // 15 discs of diameter 0.4 cover 0.31 of the 2 × 3 layer, well below random sequential
  // addition's jamming coverage (0.547): every one finds room.
  for (int k = 0; k < 15; ++k) {
    const auto c = random_clear_centre(region, r, 10000, rng, grid, x, radius);
    REQUIRE(c);
    grid.insert(static_cast<std::uint32_t>(x.size()), *c, r);
    x.push_back(*c);
    radius.push_back(r);
  }
  // No two overlap, measured across the periodic faces (brute force).
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      REQUIRE(region.box.minimum_image(x[j] - x[i]).norm() >= 2.0 * r);
    }
  }
  // No room: in the walled unit cube a sphere of radius 0.3 at the centre leaves none for a
  // second one, whose centre lies in [0.3, 0.7]³, at most √3·0.2 ≈ 0.35 < 0.6 from it.
  PlacementRegion cube;
  cube.box.lower = Vec3::Zero();
  cube.box.upper = Vec3::Ones();
  CellGrid one(cube.box, 0.3, 0.3, 0.0);
  const std::vector<Vec3> centre{Vec3::Constant(0.5)};
  const std::vector<double> big{0.3};
  one.insert(0, centre[0], 0.3);
  CHECK_FALSE(random_clear_centre(cube, 0.3, 500, rng, one, centre, big));
  // A small one still finds a corner.
  CHECK(random_clear_centre(cube, 0.05, 500, rng, one, centre, big));
}
