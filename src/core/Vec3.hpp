// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace beadpack {

/// A point or vector in metres (or m/s, N, ... as the name says); Eigen for the algebra.
using Vec3 = Eigen::Vector3d;

}  // namespace beadpack
