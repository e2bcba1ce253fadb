// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "support/Lattices.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace beadpack::test::lattices {

namespace {
std::vector<Vec3> basis(Lattice lattice) {
  switch (lattice) {
    case Lattice::SimpleCubic:
      return {Vec3(0, 0, 0)};
    case Lattice::BodyCentred:
      return {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0.5)};
    case Lattice::FaceCentred:
      return {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};
  }
  return {};
}
}  // namespace

double touching_edge(Lattice lattice, double d) {
  switch (lattice) {
    case Lattice::SimpleCubic:
      return d;
    case Lattice::BodyCentred:
      return 2.0 * d / std::sqrt(3.0);
    case Lattice::FaceCentred:
      return std::sqrt(2.0) * d;
  }
  return d;
}

std::vector<Vec3> lattice_points(Lattice lattice, std::array<int, 3> cells, double a,
                                 const Vec3& origin) {
  std::vector<Vec3> points;
  const auto b = basis(lattice);
  for (int k = 0; k < cells[2]; ++k)
    for (int j = 0; j < cells[1]; ++j)
      for (int i = 0; i < cells[0]; ++i)
        for (const Vec3& u : b) points.push_back(origin + a * (Vec3(i, j, k) + u));
  return points;
}

Packing periodic_lattice(Lattice lattice, std::array<int, 3> cells, double d) {
  const double a = touching_edge(lattice, d);
  Packing p;
  p.container = Container::box(a * Vec3(cells[0], cells[1], cells[2]), {true, true, true});
  p.species_names = {"L"};
  // Shifted by a quarter cell so that no centre sits on the periodic boundary.
  for (const Vec3& x : lattice_points(lattice, cells, a, Vec3::Constant(0.25 * a)))
    p.add(x, 0.5 * d, 0);
  return p;
}

Packing lattice_block(Lattice lattice, std::array<int, 3> cells, double d) {
  const double a = touching_edge(lattice, d);
  const auto points = lattice_points(lattice, cells, a, Vec3::Constant(0.5 * d));
  Vec3 top = Vec3::Constant(-std::numeric_limits<double>::infinity());
  for (const Vec3& x : points) top = top.cwiseMax(x);
  Packing p;
  p.container = Container::box(top + Vec3::Constant(0.5 * d));
  p.species_names = {"L"};
  for (const Vec3& x : points) p.add(x, 0.5 * d, 0);
  return p;
}

Packing periodic_sc_with_centres(std::array<int, 3> cells, double big_d) {
  const double a = big_d;
  Packing p;
  p.container = Container::box(a * Vec3(cells[0], cells[1], cells[2]), {true, true, true});
  p.species_names = {"L", "S"};
  const Vec3 shift = Vec3::Constant(0.25 * a);
  for (const Vec3& x : lattice_points(Lattice::SimpleCubic, cells, a, shift))
    p.add(x, 0.5 * big_d, 0);
  const double small_d = (std::sqrt(3.0) - 1.0) * big_d;
  for (const Vec3& x :
       lattice_points(Lattice::SimpleCubic, cells, a, shift + Vec3::Constant(0.5 * a)))
    p.add(x, 0.5 * small_d, 1);
  return p;
}

}  // namespace beadpack::test::lattices
