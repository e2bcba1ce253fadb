// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// deposition at the edges of its geometry (issue 16, "Hard cases"): drops that meet a maximum
// of their path exactly (a sphere's top, a groove's top) or start on the wall, and beads
// nearly as wide as the vessel. Single drops are checked against rest positions derived by
// hand; whole runs get the verdict of HardCases.hpp. [slow][hard]: out of the fast loop.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "HardCases.hpp"
#include "packers/deposition/Depositor.hpp"

using namespace beadpack;
using Catch::Matchers::WithinAbs;

namespace {

bool has(const DropResult& r, Support s) {
  for (int k = 0; k < r.support_count; ++k) {
    if (r.supports[static_cast<std::size_t>(k)] == s) return true;
  }
  return false;
}
constexpr Support base{Support::Kind::Base, 0};
constexpr Support cylinder_wall{Support::Kind::Wall, 4};

}  // namespace

TEST_CASE("deposition hard case: a drop exactly over the top of a sphere that touches the wall",
          "[deposition][slow][hard]") {
  // Cylinder of radius 5, spheres of radius 1: the mover's centre stays within W = 4 of the
  // axis. A sphere at (4, 0, 1) touches the wall; the drop from (4, 0) lands on its top, where
  // the wall stops the roll outwards: it slides down the groove of the sphere and the wall
  // (|p_xy| = 4, |p − (4, 0, 1)| = 2) to the base, at the azimuth θ with 2·4·sin(θ/2) = 2.
  Depositor dep(Container::cylinder(10.0, 10.0), 1.0, 1.0, 3, 100);
  dep.add(Vec3(4, 0, 1), 1.0);
  const DropResult r = dep.drop(4.0, 0.0, 1.0);
  const double theta = 2.0 * std::asin(0.25);
  CHECK_THAT(r.centre.z(), WithinAbs(1.0, tol::round_off));
  CHECK_THAT(std::hypot(r.centre.x(), r.centre.y()), WithinAbs(4.0, tol::round_off));
  CHECK_THAT(std::abs(std::atan2(r.centre.y(), r.centre.x())), WithinAbs(theta, tol::geometry));
  CHECK(has(r, base));
  CHECK(has(r, cylinder_wall));
}

TEST_CASE("deposition hard case: a drop exactly over the top of a groove rolls down it",
          "[deposition][slow][hard]") {
  // Two touching spheres of radius a on the base, centres (5 ± a, 5, a): the mover dropped
  // over their midpoint meets both at once, at the top of the groove circle (plane x = 5,
  // radius √3 a about (5, 5, a)); it rolls down one side to the base, at y = 5 ± √3 a.
  const double a = 1.0;
  Depositor dep(Container::box(Vec3(10, 10, 10)), a, a, 3, 100);
  dep.add(Vec3(5 - a, 5, a), a);
  dep.add(Vec3(5 + a, 5, a), a);
  const DropResult r = dep.drop(5.0, 5.0, a);
  CHECK_THAT(r.centre.x(), WithinAbs(5.0, tol::geometry));
  CHECK_THAT(std::abs(r.centre.y() - 5.0), WithinAbs(std::sqrt(3.0) * a, tol::geometry));
  CHECK_THAT(r.centre.z(), WithinAbs(a, tol::round_off));
  CHECK(has(r, base));
  CHECK(r.support_count == 3);
}

TEST_CASE("deposition hard case: over the top of a sphere in a vessel just over two wide",
          "[deposition][slow][hard]") {
  // Cylinder of radius 2, spheres of radius 1 (W = 1); one sphere on the axis. Dropped over
  // its top, the mover rolls out to the wall and then lies in a horizontal groove
  // (|p_xy| = 1, z = 1 + √3): held by the sphere and the wall alone (the weight lies between
  // their normals), at rest wherever it is on that circle.
  Depositor dep(Container::cylinder(4.0, 10.0), 1.0, 1.0, 3, 100);
  dep.add(Vec3(0, 0, 1), 1.0);
  const DropResult r = dep.drop(0.0, 0.0, 1.0);
  CHECK_THAT(r.centre.z(), WithinAbs(1.0 + std::sqrt(3.0), tol::geometry));
  CHECK_THAT(std::hypot(r.centre.x(), r.centre.y()), WithinAbs(1.0, tol::geometry));
  CHECK(has(r, cylinder_wall));
  CHECK(has(r, {Support::Kind::Sphere, 0}));
}

TEST_CASE("deposition hard case: beads nearly as wide as the vessel stack up",
          "[deposition][slow][hard]") {
  // d = 0.99 D: each bead can only rest on the one below, offset sideways by at most
  // 2 W = D − d, so each centre is at least √(d² − (D − d)²) above the last.
  test::MonoScene m;
  m.vessel_diameter = 0.01;
  m.d = 0.99 * m.vessel_diameter;
  m.height = 0.1;
  m.count = 6;
  const Scene scene = m.scene();
  const RunResult result = test::run_quietly(Method::Deposition, scene);
  test::require_sound(result, scene, tol::hard_overlap_rel);
  const double play = m.vessel_diameter - m.d;
  const double rise = std::sqrt(m.d * m.d - play * play);
  std::vector<double> z;
  for (const Vec3& x : result.packing.x) z.push_back(x.z());
  std::sort(z.begin(), z.end());
  CHECK_THAT(z.front(), WithinAbs(0.5 * m.d, tol::round_off * m.d));
  for (std::size_t k = 1; k < z.size(); ++k) CHECK(z[k] - z[k - 1] >= rise * (1 - tol::geometry));
}

TEST_CASE("deposition hard case: size ratio 10", "[deposition][slow][hard]") {
  // 2 mm and 0.2 mm beads, S 10 % of the solid: N_S / N_L = (0.1 / 0.9) · 10³ ≈ 111, so 18 L
  // and 1,982 S. A small bead falls into the grooves between large ones and rests on
  // supports of both sizes; the cell grid holds both sizes. Every rest position is exact
  // (closed form), so overlaps are round-off.
  const Scene scene = test::binary_scene(10.0, 0.1, 2000);
  const RunResult result = test::run_quietly(Method::Deposition, scene);
  test::require_sound(result, scene, tol::hard_overlap_rel);
  std::size_t small = 0;
  for (const std::uint16_t s : result.packing.species) small += s == 1 ? 1 : 0;
  CHECK(small == planned_count(scene) - 18);
  // Each bead rests on something: none lower than its radius above the floor (round-off).
  for (std::size_t i = 0; i < result.packing.size(); ++i)
    CHECK(result.packing.x[i].z() >= result.packing.r[i] * (1.0 - tol::round_off));
}
