// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>

#include "core/Packing.hpp"

namespace beadpack {

/// Reads a packing CSV: a header naming the columns id, species, x, y, z and r (the order
/// beadpack writes is `id,species,x,y,z,r`; other orders and extra columns are accepted,
/// `radius` for `r` too, or `diameter` instead of it), then one sphere per line: integer id,
/// species name, centre and radius in metres. Blank lines and lines starting with '#' are
/// skipped; fields may be padded with blanks. `species_names` lists the names in order of
/// first appearance; `species[i]` indexes it. The container is left default (not stored in
/// the file): the caller sets it. InputError naming the file, the line and the column for
/// an empty file, a bad header, a wrong field count, a non-numeric, nan or inf number, a
/// radius ≤ 0, a duplicate id, binary bytes or a truncated last line.
Packing read_packing_csv(const std::filesystem::path& path);

/// The packing as CSV text: header `id,species,x,y,z,r`, one line per sphere in packing
/// order, numbers in shortest round-trip form (reading them back gives the same bits).
/// InputError when a species name cannot be written as a CSV field (empty, or holding a
/// comma, a quote, a control character or leading/trailing blanks).
std::string packing_to_csv(const Packing& packing);

/// Writes packing_to_csv(packing) to `path` through a temporary file and a rename.
void write_packing_csv(const std::filesystem::path& path, const Packing& packing);

}  // namespace beadpack
