// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/Packing.hpp"
#include "core/Vec3.hpp"

namespace beadpack {

/// One frame of a LAMMPS/LIGGGHTS text dump: the spheres and the simulation box around them.
struct LammpsDump {
  Packing packing;  ///< container left default: the caller sets it
  std::int64_t timestep = 0;
  Vec3 lower = Vec3::Zero();  ///< box lower bounds, m (a triclinic box: its bounding box)
  Vec3 upper = Vec3::Zero();  ///< box upper bounds, m
  std::array<bool, 3> periodic{false, false, false};  ///< boundary flag "pp" per axis
  bool triclinic = false;                             ///< BOX BOUNDS carried xy xz yz tilt factors
};

/// Reads the last frame of a LAMMPS/LIGGGHTS text dump (`ITEM: TIMESTEP`, `NUMBER OF ATOMS`,
/// `BOX BOUNDS`, then `ITEM: ATOMS` naming the columns, in any order; other ITEM sections
/// such as UNITS or TIME are skipped). Positions come from x y z, else xu yu zu, else the
/// scaled xs ys zs / xsu ysu zsu (mapped through the box bounds; not for triclinic boxes),
/// taken as written (not wrapped into a periodic box). The radius comes from `radius`, else
/// `diameter` / 2. `id` is optional (else 1..N in file order); `type` is optional (else all
/// type 1). Type t becomes species index t - 1, named `type_names[t - 1]` when names are
/// given (then species_names = type_names, and a type beyond them is an error) or "1", "2",
/// ... up to the largest type otherwise. Extra columns are ignored. InputError naming the file,
/// the line and the column for anything malformed: missing items or columns, wrong field
/// counts, non-numeric, nan or inf values, radius ≤ 0, duplicate ids, fewer or more atom
/// lines than NUMBER OF ATOMS, binary bytes, a truncated last line.
LammpsDump read_lammps_dump_frame(const std::filesystem::path& path,
                                  const std::vector<std::string>& type_names = {});

/// read_lammps_dump_frame(path, type_names).packing.
Packing read_lammps_dump(const std::filesystem::path& path,
                         const std::vector<std::string>& type_names = {});

/// One dump frame: `ITEM: TIMESTEP`, `NUMBER OF ATOMS`, `BOX BOUNDS` (pp on the periodic
/// axes of a box container, else ff) and `ATOMS id type x y z radius` with type = species
/// index + 1, numbers in shortest round-trip form. The box is the container's bounds on
/// periodic axes; on the others the container's bounds (where it has extent) grown to hold
/// every sphere, so OVITO and LAMMPS see all atoms inside.
std::string packing_to_dump(const Packing& packing, std::int64_t timestep = 0);

/// Writes packing_to_dump(packing, timestep) to `path` through a temporary file and a rename.
void write_lammps_dump(const std::filesystem::path& path, const Packing& packing,
                       std::int64_t timestep = 0);

}  // namespace beadpack
