// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>

#include "core/Packing.hpp"

namespace beadpack {

/// The packing as a legacy VTK (version 3.0) ASCII POLYDATA file: POINTS (sphere centres, m),
/// one VERTICES cell per point, and POINT_DATA scalars `radius` (m, double), `diameter`
/// (m, double) and `species` (the species index, int; the title line lists index=name).
/// In ParaView: Glyph filter, glyph type Sphere, Scale Array `diameter`, Scale Factor 1
/// (the Sphere glyph has radius 0.5) shows the beads at their true size; color by `species`.
/// For OVITO write a LAMMPS dump instead (io/LammpsDump.hpp): OVITO reads legacy VTK as a
/// mesh, but a dump's `radius` column as particle radii.
std::string packing_to_vtk(const Packing& packing);

/// Writes packing_to_vtk(packing) to `path` through a temporary file and a rename.
void write_vtk(const std::filesystem::path& path, const Packing& packing);

}  // namespace beadpack
