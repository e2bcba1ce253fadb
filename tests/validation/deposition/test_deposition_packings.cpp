// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Whole drop-and-roll packings against published figures and invariants. Visscher &
// Bolsterli, Nature 239 (1972) 504 (doi:10.1038/239504a0): monodisperse bulk fraction 0.582.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/Invariants.hpp"
#include "packers/deposition/Deposition.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;

namespace {

constexpr double d_large = 1.0e-3;  // m

// A box periodic in x and y (no side walls: the bulk is all there is) of side `side` d_large.
Scene box_scene(std::size_t count, double side, double small_fraction) {
  Scene s;
  s.name = "deposition-validation";
  s.container =
      Container::box(Vec3(side * d_large, side * d_large, 200 * d_large), {true, true, false});
  s.species.push_back({"L", 1000.0, SizeDistribution::fixed(d_large)});
  if (small_fraction > 0.0) {
    s.species.push_back({"S", 1000.0, SizeDistribution::fixed(d_large / 3.0)});
    s.composition.volume_fractions = {1.0 - small_fraction, small_fraction};
  } else {
    s.composition.volume_fractions = {1.0};
  }
  s.composition.count = count;
  return s;
}

// Exact volume of a sphere between two horizontal planes.
double slab_volume(double zc, double r, double lo, double hi) {
  const double a = std::clamp(lo - zc, -r, r);
  const double b = std::clamp(hi - zc, -r, r);
  if (!(b > a)) return 0.0;
  const auto F = [&](double u) { return std::numbers::pi * (r * r * u - u * u * u / 3.0); };
  return F(b) - F(a);
}

// Bulk (sensor) fraction of a packing in a box periodic in x, y: solid volume between the
// planes `base_inset` above the base and `top_inset` below the bed top (the mean z + r of the
// highest 2 % of spheres, a proxy of the free surface), each sphere cut exactly by the planes.
double bulk_fraction(const Packing& p, double base_inset, double top_inset) {
  std::vector<double> tops;
  for (std::size_t i = 0; i < p.size(); ++i) tops.push_back(p.x[i].z() + p.r[i]);
  std::sort(tops.begin(), tops.end());
  const std::size_t k = std::max<std::size_t>(1, tops.size() / 50);
  double top = 0.0;
  for (std::size_t i = tops.size() - k; i < tops.size(); ++i) top += tops[i];
  top /= static_cast<double>(k);
  const double lo = base_inset;
  const double hi = top - top_inset;
  double solid = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) solid += slab_volume(p.x[i].z(), p.r[i], lo, hi);
  return solid / (p.container.size.x() * p.container.size.y() * (hi - lo));
}

}  // namespace

TEST_CASE(
    "monodisperse drop and roll: bulk fraction 0.58 ± 0.01, every sphere supported, no overlap",
    "[deposition][validation]") {
  // N = 20000 spheres of d = 1 mm in a 20 d × 20 d periodic box (bed ≈ 45 d); seeds 1 and 2.
  // The band 0.58 ± 0.01 is the issue's: Visscher & Bolsterli report 0.582, a public
  // drop-and-roll code measured 0.580–0.581; the statistical error of one 20 d × 20 d × 35 d
  // sensor is ~0.002.
  SilentProgress quiet;
  for (std::uint64_t seed : {1u, 2u}) {
    const Scene scene = box_scene(20000, 20.0, 0.0);
    const RunResult run = run_deposition(scene, seed, quiet);
    const Packing& p = run.packing;
    REQUIRE(p.size() == 20000);
    REQUIRE(packing_problems(p).empty());
    // Sensor: 5 d above the base (the base orders the first layers) and 5 d below the top.
    const double phi = bulk_fraction(p, 5 * d_large, 5 * d_large);
    INFO("seed " << seed << ": bulk phi " << phi << ", run's own (sensor) "
                 << run.info.packing_fraction);
    WARN("seed " << seed << ": bulk phi " << phi << ", run's own (sensor) "
                 << run.info.packing_fraction);
    CHECK(phi > 0.57);
    CHECK(phi < 0.59);
    CHECK_THAT(run.info.packing_fraction,
               Catch::Matchers::WithinAbs(phi, 0.01));  // the run's own sensor
    // Overlaps: round-off only (the positions are closed-form contact points).
    CHECK(find_overlaps(p, tol::hard_overlap_rel).empty());
    CHECK(run.info.max_overlap_rel <= tol::hard_overlap_rel);
    // Every rest passed the packer's independent support check (≥ 3 supports holding the
    // weight in their cone, or the base).
    const auto* unstable = run.info.find("unstable_count");
    REQUIRE(unstable);
    CHECK(std::get<std::int64_t>(*unstable) == 0);
    const auto* supports = run.info.find("mean_supports");
    REQUIRE(supports);
    // Off the base every sphere has ≥ 3; the base layer (≈ 2 % of a 45 d bed) has 1–3.
    CHECK(std::get<double>(*supports) > 2.9);
  }
}

TEST_CASE("every sphere off the base rests on at least three supports holding its weight",
          "[deposition][validation]") {
  // Rebuilt from the packing alone: the contacts of each sphere with spheres placed before it
  // (within 1e-9 d) and the walls. Off the base, its weight must lie in the cone of those
  // contact normals with at least three of them, i.e. its centre projects inside a triangle
  // of supports (Visscher & Bolsterli's rest rule).
  SilentProgress quiet;
  Scene scene = box_scene(3000, 10.0, 0.0);
  scene.container =
      Container::box(Vec3(10 * d_large, 10 * d_large, 100 * d_large), {true, false, false});
  const RunResult run = run_deposition(scene, 7, quiet);
  const Packing& p = run.packing;
  std::size_t off_base = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.r[i];
    if (p.x[i].z() - r < tol::geometry * d_large) continue;  // on the base: a plane holds it alone
    ++off_base;
    std::vector<Vec3> n;
    for (std::size_t j = 0; j < i; ++j) {
      Vec3 d = p.x[i] - p.x[j];
      d.x() -= p.container.size.x() * std::round(d.x() / p.container.size.x());  // periodic x
      if (d.norm() - r - p.r[j] < tol::geometry * d_large) n.push_back(d.normalized());
    }
    if (p.x[i].y() - r < tol::geometry * d_large) n.push_back(Vec3::UnitY());
    if (p.container.size.y() - p.x[i].y() - r < tol::geometry * d_large)
      n.push_back(-Vec3::UnitY());
    INFO("sphere " << i << " at z " << p.x[i].z() << " has " << n.size() << " supports");
    REQUIRE(n.size() >= 3);
    bool held = false;
    for (std::size_t a = 0; a < n.size() && !held; ++a)
      for (std::size_t b = a + 1; b < n.size() && !held; ++b)
        for (std::size_t c = b + 1; c < n.size() && !held; ++c) {
          Eigen::Matrix3d N;
          N << n[a], n[b], n[c];
          if (std::abs(N.determinant()) < 1e-12) continue;
          const Vec3 f = N.partialPivLu().solve(Vec3::UnitZ());
          held = f.minCoeff() >= -tol::geometry;
        }
    CHECK(held);
  }
  CHECK(off_base > p.size() / 2);
}

TEST_CASE("same seed, same packing, and another seed, another packing",
          "[deposition][validation]") {
  SilentProgress quiet;
  Scene scene = box_scene(2000, 10.0, 0.25);
  const RunResult a = run_deposition(scene, 11, quiet);
  const RunResult b = run_deposition(scene, 11, quiet);
  const RunResult c = run_deposition(scene, 12, quiet);
  CHECK(a.packing == b.packing);  // bit-identical
  CHECK_FALSE(a.packing == c.packing);
}

TEST_CASE("binary 1:3 with 25 vol% small packs denser than monodisperse",
          "[deposition][validation]") {
  // Size ratio 3, 25 % of the solid volume small (a public drop-and-roll code gives ≈ 0.645
  // in a vessel; monodisperse 0.58). Seed 3. Monodisperse: N = 20000 in 20 d × 20 d (bed
  // ≈ 45 d). Binary: 25 vol% small at size ratio 3 is 9 small per large by number; N = 50000
  // (5000 L + 45000 S) in 20 d × 20 d gives a bed of ≈ 16 d, sensor 10 d between the insets.
  SilentProgress quiet;
  const RunResult mono = run_deposition(box_scene(20000, 20.0, 0.0), 3, quiet);
  const RunResult bin = run_deposition(box_scene(50000, 20.0, 0.25), 3, quiet);
  const double phi_mono = bulk_fraction(mono.packing, 5 * d_large, 5 * d_large);
  const double phi_bin = bulk_fraction(bin.packing, 5 * d_large, 5 * d_large);
  INFO("mono " << phi_mono << ", binary " << phi_bin);
  CHECK(phi_bin > phi_mono + 0.02);  // ≈ 0.06 denser in published drop-and-roll packings
  WARN("bulk phi: monodisperse " << phi_mono << ", binary 1:3 " << phi_bin);
  CHECK(find_overlaps(bin.packing, tol::hard_overlap_rel).empty());
  CHECK(std::get<std::int64_t>(*bin.info.find("unstable_count")) == 0);
}

TEST_CASE("more trials per sphere (keep the lowest drop) pack denser", "[deposition][validation]") {
  // Jodrey & Tory's "tapped" variant: of k drops the lowest rest is kept. N = 8000 in a
  // 15 d × 15 d periodic box (bed ≈ 40 d), seed 4: k = 4 must beat k = 1 by more than the
  // statistical error of the sensor (~0.003); the paper-mono-35mm scene gives 0.585 → 0.596.
  SilentProgress quiet;
  Scene scene = box_scene(8000, 15.0, 0.0);
  const RunResult one = run_deposition(scene, 4, quiet);
  scene.deposition.trials = 4;
  const RunResult four = run_deposition(scene, 4, quiet);
  const double phi1 = bulk_fraction(one.packing, 5 * d_large, 5 * d_large);
  const double phi4 = bulk_fraction(four.packing, 5 * d_large, 5 * d_large);
  WARN("bulk phi: trials 1 " << phi1 << ", trials 4 " << phi4);
  CHECK(phi4 > phi1 + 0.005);
  CHECK(find_overlaps(four.packing, tol::hard_overlap_rel).empty());
  CHECK(std::get<std::int64_t>(*four.info.find("unstable_count")) == 0);
}
