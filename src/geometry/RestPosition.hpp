// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Closed-form geometry of drop and roll: where the centre of a sphere touching other spheres,
// flat walls and a cylinder wall can be. Visscher & Bolsterli, Nature 239 (1972) 504,
// doi:10.1038/239504a0; Jodrey & Tory, Simulation 32 (1979) 1, doi:10.1177/003754977903200102.
//
// Everything is written for the *centre* of the moving sphere (radius r): touching a sphere
// of centre c and radius r_k puts it on the centre sphere |p − c| = r + r_k; touching a flat
// wall puts it on a plane shifted by r; touching the cylinder wall of radius R_c puts it on
// the cylinder x² + y² = (R_c − r)². Units are metres throughout.

#include <Eigen/Geometry>
#include <array>
#include <optional>

#include "core/Vec3.hpp"

namespace beadpack {

/// |p − c| = R: where a centre touches a sphere (R = sum of the radii, m).
struct CentreSphere {
  Vec3 c = Vec3::Zero();
  double R = 0.0;
};

/// n·p = offset with n a unit normal pointing to the free side: where a centre touches a flat
/// wall (offset in m).
struct CentrePlane {
  Vec3 n = Vec3::UnitZ();
  double offset = 0.0;
};

/// A circle in space: centre + radius (cos φ e1 + sin φ e2). `e1` is horizontal and e2.z ≥ 0,
/// so the height along it is centre.z + radius e2.z sin φ (top at φ = π/2, bottom at −π/2).
struct Circle {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;  ///< m
  Vec3 axis = Vec3::UnitZ();
  Vec3 e1 = Vec3::UnitX();
  Vec3 e2 = Vec3::UnitY();
  Vec3 at(double phi) const;
  /// The angle of a point of the circle (its projection on the circle's plane).
  double angle_of(const Vec3& p) const;
};

/// Roots φ ∈ (−π, π] of a cos φ + b sin φ = c (count 0, 1 or 2, in `roots`).
int solve_cos_sin(double a, double b, double c, std::array<double, 2>& roots);

/// The circle where two centre spheres meet (a groove between two supports); none when they
/// do not meet or are concentric.
std::optional<Circle> sphere_sphere_circle(const CentreSphere& a, const CentreSphere& b);
/// The circle where a centre sphere meets a plane.
std::optional<Circle> sphere_plane_circle(const CentreSphere& a, const CentrePlane& plane);

/// Height of the centre when a sphere falling vertically along (x, y) first meets `a`.
std::optional<double> drop_height(double x, double y, const CentreSphere& a);

/// Angles where a circle meets a centre sphere / a plane (count, in `phi`).
int circle_meets_sphere(const Circle& circle, const CentreSphere& s, std::array<double, 2>& phi);
int circle_meets_plane(const Circle& circle, const CentrePlane& plane, std::array<double, 2>& phi);
/// Angles where a circle meets the vertical cylinder x² + y² = W² (a trigonometric polynomial
/// of degree 2: at most 4 roots, isolated by sampling and refined to round-off).
int circle_meets_cylinder(const Circle& circle, double W, std::array<double, 4>& phi);

// Rest positions: the centre touching three supports at once. Two such points exist in
// general (mirror images); the one nearest `hint` (the point the rolling sphere came from)
// is returned. Empty when the supports have no common point.

/// On three spheres (trilateration).
std::optional<Vec3> rest_on_three_spheres(const CentreSphere& a, const CentreSphere& b,
                                          const CentreSphere& c, const Vec3& hint);
/// On two spheres and a flat wall or the base.
std::optional<Vec3> rest_on_two_spheres_and_plane(const CentreSphere& a, const CentreSphere& b,
                                                  const CentrePlane& plane, const Vec3& hint);
/// On one sphere and two planes (a flat wall and the base, or a corner of two walls).
std::optional<Vec3> rest_on_sphere_and_two_planes(const CentreSphere& a, const CentrePlane& p,
                                                  const CentrePlane& q, const Vec3& hint);
/// On two spheres and the cylinder wall (centre cylinder radius W).
std::optional<Vec3> rest_on_two_spheres_and_cylinder(const CentreSphere& a, const CentreSphere& b,
                                                     double W, const Vec3& hint);
/// On one sphere, a horizontal plane (the base) and the cylinder wall.
std::optional<Vec3> rest_on_sphere_plane_cylinder(const CentreSphere& a, const CentrePlane& plane,
                                                  double W, const Vec3& hint);

}  // namespace beadpack
