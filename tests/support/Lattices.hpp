// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Crystal fixtures with exactly known answers: simple cubic (φ = π/6, CN 6), body-centred
// cubic (φ = π√3/8, CN 8 at contact, 14 with the second shell), face-centred cubic
// (φ = π/√18, CN 12), and simple cubic L with one S at each cube centre touching its 8
// corners (N_LL 6, N_LS 8, N_SL 8, N_SS 0).

#include <array>
#include <vector>

#include "core/Packing.hpp"

namespace beadpack::test::lattices {

enum class Lattice { SimpleCubic, BodyCentred, FaceCentred };

/// The cube edge at which equal spheres of diameter `d` touch their nearest neighbors:
/// SC d, BCC 2d/√3, FCC √2 d.
double touching_edge(Lattice lattice, double d);

/// Lattice points of `cells` cubic cells of edge `a` whose lower corner is `origin` (1, 2 or
/// 4 points per cell, each in [origin, origin + cells·a) per axis).
std::vector<Vec3> lattice_points(Lattice lattice, std::array<int, 3> cells, double a,
                                 const Vec3& origin = Vec3::Zero());

/// Touching spheres (species "L", diameter `d`) on the lattice in a periodic box of exactly
/// `cells` cells: every sphere sees the bulk.
Packing periodic_lattice(Lattice lattice, std::array<int, 3> cells, double d);

/// Touching spheres on the lattice as a finite block in a closed box that it touches on every
/// side (the block's outermost spheres touch the walls).
Packing lattice_block(Lattice lattice, std::array<int, 3> cells, double d);

/// Simple cubic L of diameter `big_d` (touching, edge big_d) with an S of diameter
/// (√3 − 1)·big_d at every cube centre, touching the cube's 8 corners; periodic box.
Packing periodic_sc_with_centres(std::array<int, 3> cells, double big_d);

}  // namespace beadpack::test::lattices
