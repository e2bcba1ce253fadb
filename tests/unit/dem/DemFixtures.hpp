// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Scenes and single-contact setups shared by the dem unit and validation tests.

#include <cmath>
#include <numbers>

#include "packers/dem/DemSolver.hpp"
#include "scene/Scene.hpp"

namespace beadpack::test {

/// A small pour: `count` beads of 2.0–2.5 mm (the paper's), 1660 kg/m³, into a cylinder of
/// `diameter` (m), Hertz E = 1e7 Pa, e = 0.5, μ = 0.3, μ_r = 0.02.
inline Scene small_pour(std::size_t count = 60, double diameter = 0.012, double height = 0.03) {
  Scene s;
  s.name = "small-pour";
  s.container = Container::cylinder(diameter, height);
  Species L;
  L.name = "L";
  L.density = 1660.0;
  L.diameter = SizeDistribution::normal(2.25e-3, 0.11e-3, 2.0e-3, 2.5e-3);
  s.species.push_back(L);
  s.composition.volume_fractions = {1.0};
  s.composition.count = count;
  Material m;
  m.normal_model = Material::NormalModel::Hertz;
  m.youngs_modulus = 1.0e7;
  m.poisson_ratio = 0.3;
  m.restitution = 0.5;
  m.friction = 0.3;
  m.wall_friction = 0.3;
  m.rolling_friction = 0.02;
  s.material = m;
  s.dem.dt_factor = 0.05;
  s.dem.settle_speed = 5e-3;
  s.dem.settle_window = 0.02;
  s.dem.max_time = 2.0;
  return s;
}

/// Solver constants for hand-built contacts: one material, no walls in reach (a box of
/// `box` m on each side, small: the cell grid spans it), gravity `g`.
inline dem::SolverConfig contact_config(const Material& m, double r, double dt, const Vec3& g,
                                        double box = 0.05) {
  dem::SolverConfig c;
  c.model = dem::make_contact_model(m);
  c.container = Container::box(Vec3(box, box, box));
  c.gravity = g;
  c.dt = dt;
  c.skin = 0.2 * r;
  c.r_min = r;
  c.r_max = r;
  return c;
}

inline double sphere_mass(double density, double r) {
  return density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

}  // namespace beadpack::test
