// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The window between two pores left by two beads after infiltration: the liquid front of
// capillary radius r_c (Laplace, r_c = 2σ|cosθ|/P) cannot pass between two beads closer than
// about 2 r_c, so the beads stay joined by a throat. Model of the paper's Fig. 14 (Hassan et
// al., DEM of porogen packing for replicated porous metals, "4.3 Window size model"),
// generalised to two radii and a gap: the front is a torus of tube radius r_c touching both
// spheres; its centre circle lies at height h from the line of centres, where h is the
// altitude of the triangle with sides r1 + r_c, r2 + r_c and the centre distance; the window
// radius is the throat h − r_c. Two touching equal spheres give √(2 R r_c + r_c²) − r_c.

namespace beadpack {

/// Radius of the window between spheres of radii `r1`, `r2` (m) whose centres are `distance`
/// (m) apart, bridged by a liquid front of radius `rc` (m), m. 0 when the front passes
/// between them (no window); with `rc` = 0, the radius of the circle where they overlap.
double window_radius(double r1, double r2, double distance, double rc);

/// The largest surface gap (m) at which two spheres of radii `r1`, `r2` still have a window
/// for a front of radius `rc` (the gap at which `window_radius` reaches 0).
double window_max_gap(double r1, double r2, double rc);

}  // namespace beadpack
