// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The packing fractions of the analysis: the one definition lives in geometry/PackingFractions
// (the packers report their own figure with it), and takes the scene's
// analysis.sensor_inset as it is (core/RegionInset).

#include "geometry/PackingFractions.hpp"
