// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Scene files written in a test: the opening most of them share (a cylinder and the paper's
// two bead species), so that each test spells out only what it is about.

#include <sstream>
#include <string>

namespace beadpack::test {

/// The paper's small beads' diameter as a TOML inline table: normal, mean 0.75 mm, sd 0.08 mm,
/// cut to 0.5–1.0 mm (as in experiments/scenes).
inline constexpr const char* paper_small_diameter =
    "{ distribution = \"normal\", mean = 0.75e-3, sd = 0.08e-3, min = 0.5e-3, max = 1.0e-3 }";

/// The TOML that opens scene `name`: [container], a cylinder of `diameter` × `height` (m), and
/// the paper's two NaCl species (1660 kg/m³): "L", 2.0–2.5 mm (normal, mean 2.25 mm, sd
/// 0.11 mm), then "S" with the diameter `small_diameter` (a TOML inline table). One key a
/// line, starting with a newline; the caller adds [composition] and the rest.
inline std::string paper_binary_scene_opening(
    const std::string& name, double diameter, double height,
    const std::string& small_diameter = paper_small_diameter) {
  std::ostringstream s;  // default formatting: 0.035 is written "0.035"
  s << "\nname = \"" << name << "\"\n"
    << "[container]\n"
    << "shape = \"cylinder\"\n"
    << "diameter = " << diameter << "\n"
    << "height = " << height << "\n"
    << "[[species]]\n"
    << "name = \"L\"\n"
    << "density = 1660.0\n"
    << "diameter = { distribution = \"normal\", mean = 2.25e-3, sd = 0.11e-3, min = 2.0e-3, max = "
       "2.5e-3 }\n"
    << "[[species]]\n"
    << "name = \"S\"\n"
    << "density = 1660.0\n"
    << "diameter = " << small_diameter << "\n";
  return s.str();
}

}  // namespace beadpack::test
