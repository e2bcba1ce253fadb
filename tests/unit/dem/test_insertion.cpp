// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Layered insertion: beads in the slab, inside the vessel, not overlapping, in pouring order.
#include <catch2/catch.hpp>

#include "DemFixtures.hpp"
#include "packers/dem/Insertion.hpp"
#include "scene/Population.hpp"
#include "support/Tolerances.hpp"

using namespace beadpack;
using namespace beadpack::dem;

TEST_CASE("a layer fills the slab without overlaps, inside the cylinder", "[dem][insertion]") {
  const Scene s = test::small_pour(500, 0.02, 0.05);
  const Population pop = draw_population(s, 3, 500);
  SolverConfig c;
  c.model = make_contact_model(*s.material);
  c.container = s.container;
  c.r_min = 1.0e-3;
  c.r_max = 1.25e-3;
  DemSolver solver(c);
  LayerInserter ins(s, 3, pop);
  InsertionState st;
  const std::size_t placed = ins.insert_layer(solver, st);
  // A 20 mm × 5 mm slab holds ~1600 mm³ × 0.25 (random addition in a thin slab) / 6 mm³ per
  // bead ≈ 60; fewer than 20 or more than 150 means the placement is broken.
  REQUIRE(placed > 20);
  REQUIRE(placed < 150);
  REQUIRE(st.next == placed);
  REQUIRE(st.layer == 1);
  const Particles& p = solver.state().particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    REQUIRE(p.r[i] == 0.5 * pop.diameter[i]);  // pouring order kept
    REQUIRE(p.x[i].z() - p.r[i] >= ins.slab_bottom());
    REQUIRE(p.x[i].z() + p.r[i] <= ins.slab_top());
    REQUIRE(std::hypot(p.x[i].x(), p.x[i].y()) + p.r[i] <= 0.01 * (1 + tol::round_off));
    REQUIRE(p.v[i].z() < -0.5 + 0.05 + tol::round_off);
    REQUIRE(p.v[i].z() > -0.5 - 0.05 - tol::round_off);
    for (std::size_t j = 0; j < i; ++j) REQUIRE((p.x[i] - p.x[j]).norm() >= p.r[i] + p.r[j]);
  }
  REQUIRE_FALSE(ins.slab_clear(p));
}
