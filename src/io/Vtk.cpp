// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Legacy VTK format: "VTK File Formats" in The VTK User's Guide (Kitware), section "Simple
// Legacy Formats": header, title (≤ 256 characters), ASCII, DATASET POLYDATA, POINTS,
// VERTICES n size, POINT_DATA with SCALARS name type 1 and LOOKUP_TABLE default.
#include "io/Vtk.hpp"

#include <stdexcept>

#include "io/AtomicFile.hpp"
#include "io/PackingFile.hpp"

namespace beadpack {

std::string packing_to_vtk(const Packing& packing) {
  using packing_text::append_integer;
  using packing_text::append_number;
  const std::size_t n = packing.size();
  if (packing.r.size() != n || packing.species.size() != n) {
    throw std::invalid_argument("packing_to_vtk: the packing's arrays differ in length");
  }
  // The title is one line of at most 255 characters: printable ASCII only.
  std::string title = "beadpack packing, " + std::to_string(n) + " spheres, SI metres; species";
  for (std::size_t s = 0; s < packing.species_names.size(); ++s) {
    title += " " + std::to_string(s) + "=" + packing.species_names[s];
  }
  for (char& c : title) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  }
  if (title.size() > 255) title.resize(255);

  std::string out;
  out.reserve(512 + n * 110);
  out.append("# vtk DataFile Version 3.0\n")
      .append(title)
      .append("\nASCII\nDATASET POLYDATA\nPOINTS ");
  append_integer(out, static_cast<std::int64_t>(n));
  out.append(" double\n");
  for (std::size_t i = 0; i < n; ++i) {
    for (Eigen::Index k = 0; k < 3; ++k) {
      if (k > 0) out.push_back(' ');
      append_number(out, packing.x[i][k]);
    }
    out.push_back('\n');
  }
  // Vertex cells make the points renderable (and countable) in ParaView without a filter.
  out.append("VERTICES ");
  append_integer(out, static_cast<std::int64_t>(n));
  out.push_back(' ');
  append_integer(out, static_cast<std::int64_t>(2 * n));
  out.push_back('\n');
  for (std::size_t i = 0; i < n; ++i) {
    out.append("1 ");
    append_integer(out, static_cast<std::int64_t>(i));
    out.push_back('\n');
  }
  out.append("POINT_DATA ");
  append_integer(out, static_cast<std::int64_t>(n));
  out.append("\nSCALARS radius double 1\nLOOKUP_TABLE default\n");
  for (std::size_t i = 0; i < n; ++i) {
    append_number(out, packing.r[i]);
    out.push_back('\n');
  }
  out.append("SCALARS diameter double 1\nLOOKUP_TABLE default\n");
  for (std::size_t i = 0; i < n; ++i) {
    append_number(out, 2.0 * packing.r[i]);
    out.push_back('\n');
  }
  out.append("SCALARS species int 1\nLOOKUP_TABLE default\n");
  for (std::size_t i = 0; i < n; ++i) {
    append_integer(out, packing.species[i]);
    out.push_back('\n');
  }
  return out;
}

void write_vtk(const std::filesystem::path& path, const Packing& packing) {
  write_file_atomic(path, packing_to_vtk(packing));
}

}  // namespace beadpack
