// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "core/SizeDistribution.hpp"

namespace beadpack {

/// One kind of bead: its name (as reports use it, "L", "S"), density and diameters.
struct Species {
  std::string name;
  double density = 0.0;  ///< kg/m³
  SizeDistribution diameter;

  bool operator==(const Species&) const = default;
};

}  // namespace beadpack
