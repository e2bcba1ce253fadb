// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// LAMMPS text dump format: https://docs.lammps.org/dump.html (dump custom; the box-bounds
// section and the scaled/unwrapped coordinate columns are described under "dump image/custom"
// and "Howto triclinic"). LIGGGHTS 3.x writes the same layout.
#include "io/LammpsDump.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "io/AtomicFile.hpp"
#include "io/PackingFile.hpp"

namespace beadpack {

namespace {

using namespace packing_text;

constexpr std::size_t kAbsent = std::numeric_limits<std::size_t>::max();

bool is_item(std::string_view line) { return trim(line).starts_with("ITEM:"); }

/// Which columns of ITEM: ATOMS hold what this reader uses.
struct Columns {
  std::size_t count = 0;
  std::size_t id = kAbsent;
  std::size_t type = kAbsent;
  std::array<std::size_t, 3> position{kAbsent, kAbsent, kAbsent};
  std::array<bool, 3> scaled{false, false, false};
  std::array<std::string_view, 3> position_name{};
  std::size_t radius = kAbsent;
  bool diameter = false;
};

Columns resolve_columns(const TextFile& file, const std::vector<std::string_view>& names) {
  Columns columns;
  columns.count = names.size();
  const auto find = [&](std::string_view name) {
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? kAbsent : static_cast<std::size_t>(it - names.begin());
  };
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(i), names[i]) !=
        names.begin() + static_cast<std::ptrdiff_t>(i)) {
      file.fail("ITEM: ATOMS names column " + quote_token(names[i]) + " twice");
    }
  }
  columns.id = find("id");
  columns.type = find("type");
  static constexpr std::array<std::array<std::string_view, 4>, 3> candidates{{
      {"x", "xu", "xs", "xsu"},
      {"y", "yu", "ys", "ysu"},
      {"z", "zu", "zs", "zsu"},
  }};
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t c = 0; c < 4 && columns.position[k] == kAbsent; ++c) {
      columns.position[k] = find(candidates[k][c]);
      columns.scaled[k] = c >= 2;
      columns.position_name[k] = candidates[k][c];
    }
    if (columns.position[k] == kAbsent) {
      file.fail("ITEM: ATOMS has no column '" + std::string(candidates[k][0]) + "' (nor " +
                std::string(candidates[k][1]) + ", " + std::string(candidates[k][2]) + ", " +
                std::string(candidates[k][3]) + "): the sphere centres are needed");
    }
  }
  columns.radius = find("radius");
  if (columns.radius == kAbsent) {
    columns.radius = find("diameter");
    columns.diameter = true;
  }
  if (columns.radius == kAbsent) {
    file.fail(
        "ITEM: ATOMS has no column 'radius' (nor 'diameter'): the sphere sizes are needed "
        "(LIGGGHTS: dump custom ... radius)");
  }
  return columns;
}

/// The box of one frame as BOX BOUNDS gives it.
struct Box {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Zero();
  std::array<bool, 3> periodic{false, false, false};
  bool triclinic = false;
};

}  // namespace

LammpsDump read_lammps_dump_frame(const std::filesystem::path& path,
                                  const std::vector<std::string>& type_names) {
  TextFile file(path);
  std::vector<std::string_view> fields;
  std::string_view line;

  // Per frame: what the header items said so far; reset when a frame's atoms are passed.
  // Plain values with flags, not std::optional: GCC 12 misreads optional<int64> as maybe unset.
  std::int64_t timestep = 0;
  bool have_timestep = false;
  std::int64_t count = 0;
  bool have_count = false;
  std::int64_t count_line = 0;
  std::optional<Box> box;
  std::int64_t frame_line = 0;  // first item of the frame being read, 0 before any
  bool any_frame = false;

  // The next line holding a header item's data; a header is never blank.
  const auto data_line = [&](std::string_view item) -> const std::vector<std::string_view>& {
    if (!file.next_line(line)) {
      file.fail_at(file.line_number(),
                   "the file ends inside ITEM: " + std::string(item) + " (truncated?)");
    }
    if (is_blank(line) || is_item(line)) {
      file.fail("expected the values of ITEM: " + std::string(item) + ", found " +
                (is_blank(line) ? std::string("an empty line") : quote_token(trim(line))));
    }
    split_whitespace(line, fields);
    return fields;
  };
  const auto header_integer = [&](std::string_view item) {
    const auto& values = data_line(item);
    const auto value = values.size() == 1 ? parse_integer(values[0]) : std::nullopt;
    if (!value)
      file.fail("ITEM: " + std::string(item) + " needs one integer, found " +
                quote_token(trim(line)));
    return *value;
  };
  const auto fewer_atoms = [&](std::int64_t read) {
    file.fail("found " + quote_token(trim(line)) + " after " + std::to_string(read) + " of the " +
              std::to_string(count) + " atoms that NUMBER OF ATOMS announced on line " +
              std::to_string(count_line) + ": fewer atom lines than announced");
  };
  const auto ends_early = [&](std::int64_t read) {
    file.fail_at(file.line_number(), "the file ends after " + std::to_string(read) + " of the " +
                                         std::to_string(count) +
                                         " atoms that NUMBER OF ATOMS announced on line " +
                                         std::to_string(count_line) + " (truncated?)");
  };

  while (true) {
    if (!file.next_line(line)) break;
    if (is_blank(line)) continue;
    if (!is_item(line)) {
      file.fail(
          "expected an 'ITEM:' line, found " + quote_token(trim(line)) +
          (any_frame || frame_line != 0 ? std::string() : std::string(": not a LAMMPS dump")));
    }
    if (frame_line == 0) frame_line = file.line_number();
    const auto item = trim(trim(line).substr(5));
    if (item == "TIMESTEP") {
      timestep = header_integer(item);
      have_timestep = true;
    } else if (item == "NUMBER OF ATOMS") {
      count = header_integer(item);
      have_count = true;
      count_line = file.line_number();
      if (count < 0) file.fail("NUMBER OF ATOMS " + std::to_string(count) + " must be >= 0");
    } else if (item.starts_with("BOX BOUNDS")) {
      Box parsed;
      split_whitespace(item.substr(10), fields);
      std::size_t first_flag = 0;
      if (fields.size() >= 3 && fields[0] == "xy" && fields[1] == "xz" && fields[2] == "yz") {
        parsed.triclinic = true;
        first_flag = 3;
      }
      const std::size_t flags = fields.size() - first_flag;
      if (flags != 0 && flags != 3) {
        file.fail(
            "ITEM: BOX BOUNDS needs three boundary flags (such as 'ff ff ff' or 'pp pp ff'), "
            "found " +
            quote_token(item.substr(10)));
      }
      for (std::size_t k = 0; k < flags; ++k) {
        const auto flag = fields[first_flag + k];
        if (flag.size() != 2 || flag.find_first_not_of("pfsm") != std::string_view::npos) {
          file.fail("ITEM: BOX BOUNDS flag " + quote_token(flag) +
                    " is not a LAMMPS boundary (two of p, f, s, m)");
        }
        parsed.periodic[k] = flag == "pp";
      }
      const std::size_t per_line = parsed.triclinic ? 3 : 2;
      static constexpr std::array<char, 3> axis{'x', 'y', 'z'};
      for (std::size_t k = 0; k < 3; ++k) {
        const auto& values = data_line("BOX BOUNDS");
        std::optional<double> lo;
        std::optional<double> hi;
        std::optional<double> tilt = 0.0;
        if (values.size() == per_line) {
          lo = parse_finite(values[0]);
          hi = parse_finite(values[1]);
          if (per_line == 3) tilt = parse_finite(values[2]);
        }
        if (!lo || !hi || !tilt) {
          file.fail("ITEM: BOX BOUNDS needs " + std::to_string(per_line) + " finite numbers for " +
                    axis[k] + " (lower, upper" + std::string(per_line == 3 ? ", tilt" : "") +
                    "), found " + quote_token(trim(line)));
        }
        if (*lo > *hi) {
          file.fail(std::string("ITEM: BOX BOUNDS: the lower ") + axis[k] + " bound " +
                    std::string(values[0]) + " exceeds the upper bound " + std::string(values[1]));
        }
        parsed.lower[static_cast<Eigen::Index>(k)] = *lo;
        parsed.upper[static_cast<Eigen::Index>(k)] = *hi;
      }
      box = parsed;
    } else if (item.starts_with("ATOMS")) {
      const std::int64_t atoms_line = file.line_number();
      if (!have_timestep || !have_count || !box) {
        file.fail(std::string("ITEM: ATOMS comes before ITEM: ") +
                  (!have_timestep ? "TIMESTEP"
                   : !have_count  ? "NUMBER OF ATOMS"
                                  : "BOX BOUNDS") +
                  " in the frame begun on line " + std::to_string(frame_line));
      }
      split_whitespace(item.substr(5), fields);
      const std::vector<std::string_view> names(fields);
      const Columns columns = resolve_columns(file, names);
      if (box->triclinic && (columns.scaled[0] || columns.scaled[1] || columns.scaled[2])) {
        file.fail(
            "scaled coordinates (xs ys zs) in a triclinic box are not supported: dump x y z "
            "instead");
      }
      const auto atoms_start = file.position();
      // Skip the atoms to see whether another frame follows: only the last one is parsed.
      for (std::int64_t k = 0; k < count; ++k) {
        if (!file.next_line(line)) ends_early(k);
        if (is_item(line)) fewer_atoms(k);
      }
      auto after = file.position();
      bool last = true;
      while (file.next_line(line)) {
        if (is_blank(line)) {
          after = file.position();
          continue;
        }
        if (!is_item(line)) {
          file.fail("expected an 'ITEM:' line after the " + std::to_string(count) +
                    " atoms that NUMBER OF ATOMS announced on line " + std::to_string(count_line) +
                    ", found " + quote_token(trim(line)) + ": more atom lines than announced");
        }
        last = false;
        break;
      }
      if (!last) {
        file.seek(after);
        have_timestep = false;
        have_count = false;
        box.reset();
        frame_line = 0;
        any_frame = true;
        continue;
      }

      // The last frame: parse its atoms.
      file.seek(atoms_start);
      LammpsDump frame;
      frame.timestep = timestep;
      frame.lower = box->lower;
      frame.upper = box->upper;
      frame.periodic = box->periodic;
      frame.triclinic = box->triclinic;
      Packing& packing = frame.packing;
      // Bounded by the file size too: a corrupt count must not reserve gigabytes.
      const auto reserve = std::min<std::size_t>(static_cast<std::size_t>(count),
                                                 file.remaining() / (2 * columns.count));
      packing.reserve(reserve);
      std::vector<std::int64_t> lines;
      lines.reserve(reserve);
      std::int64_t max_type = 1;
      const auto number = [&](std::size_t column) {
        const auto value = parse_finite(fields[column]);
        if (!value) {
          file.fail("column " + quote_token(names[column]) + ": " + quote_token(fields[column]) +
                    " is not a finite number");
        }
        return *value;
      };
      for (std::int64_t k = 0; k < count; ++k) {
        file.next_line(line);  // present: checked while skipping
        split_whitespace(line, fields);
        if (fields.size() != columns.count) {
          file.fail("has " + std::to_string(fields.size()) + " fields, ITEM: ATOMS on line " +
                    std::to_string(atoms_line) + " names " + std::to_string(columns.count) +
                    " columns");
        }
        std::int64_t id = k + 1;
        if (columns.id != kAbsent) {
          const auto value = parse_integer(fields[columns.id]);
          if (!value)
            file.fail("column 'id': " + quote_token(fields[columns.id]) + " is not an integer");
          id = *value;
        }
        std::int64_t type = 1;
        if (columns.type != kAbsent) {
          const auto value = parse_integer(fields[columns.type]);
          if (!value || *value < 1 || *value > 65536) {
            file.fail("column 'type': " + quote_token(fields[columns.type]) +
                      " is not an atom type (an integer 1..65536)");
          }
          type = *value;
        }
        if (!type_names.empty() && type > static_cast<std::int64_t>(type_names.size())) {
          file.fail("column 'type': type " + std::to_string(type) +
                    " has no species name (the names given cover types 1.." +
                    std::to_string(type_names.size()) + ")");
        }
        max_type = std::max(max_type, type);
        Vec3 centre;
        for (std::size_t a = 0; a < 3; ++a) {
          const auto e = static_cast<Eigen::Index>(a);
          const double value = number(columns.position[a]);
          centre[e] =
              columns.scaled[a] ? box->lower[e] + value * (box->upper[e] - box->lower[e]) : value;
        }
        double radius = number(columns.radius);
        if (columns.diameter) radius *= 0.5;
        if (!(radius > 0.0)) {
          file.fail("column " + quote_token(names[columns.radius]) + ": " +
                    quote_token(fields[columns.radius]) + " must be > 0 (metres)");
        }
        packing.id.push_back(id);
        packing.x.push_back(centre);
        packing.r.push_back(radius);
        packing.species.push_back(static_cast<std::uint16_t>(type - 1));
        lines.push_back(file.line_number());
      }
      if (columns.id != kAbsent) check_unique_ids(file, packing.id, lines);
      if (!type_names.empty()) {
        packing.species_names = type_names;
      } else {
        for (std::int64_t t = 1; t <= max_type; ++t)
          packing.species_names.push_back(std::to_string(t));
      }
      return frame;
    } else {
      // UNITS, TIME and other sections this reader does not use: skip to the next item.
      while (true) {
        const auto mark = file.position();
        if (!file.next_line(line)) break;
        if (is_item(line)) {
          file.seek(mark);
          break;
        }
      }
    }
  }
  if (frame_line != 0) {
    file.fail_at(file.line_number(), "the file ends inside the frame begun on line " +
                                         std::to_string(frame_line) +
                                         ", before its ITEM: ATOMS (truncated?)");
  }
  file.fail_file(file.line_number() == 0 ? "empty file: a LAMMPS dump starts with 'ITEM: TIMESTEP'"
                                         : "no 'ITEM: ATOMS' section: not a LAMMPS dump");
}

Packing read_lammps_dump(const std::filesystem::path& path,
                         const std::vector<std::string>& type_names) {
  return read_lammps_dump_frame(path, type_names).packing;
}

std::string packing_to_dump(const Packing& packing, std::int64_t timestep) {
  const std::size_t n = packing.size();
  if (packing.r.size() != n || packing.id.size() != n || packing.species.size() != n) {
    throw std::invalid_argument("packing_to_dump: the packing's arrays differ in length");
  }
  const Container& container = packing.container;
  Vec3 lower = container.lower();
  Vec3 upper = container.upper();
  std::array<bool, 3> periodic{false, false, false};
  for (Eigen::Index k = 0; k < 3; ++k) {
    periodic[static_cast<std::size_t>(k)] =
        !container.is_cylinder() && container.periodic[static_cast<std::size_t>(k)];
    if (periodic[static_cast<std::size_t>(k)] || n == 0) continue;
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    for (std::size_t i = 0; i < n; ++i) {
      low = std::min(low, packing.x[i][k] - packing.r[i]);
      high = std::max(high, packing.x[i][k] + packing.r[i]);
    }
    // A container that was never set (as after reading a CSV) has no extent: the spheres'
    // bounds alone then make the box.
    if (upper[k] > lower[k]) {
      lower[k] = std::min(lower[k], low);
      upper[k] = std::max(upper[k], high);
    } else {
      lower[k] = low;
      upper[k] = high;
    }
  }
  std::string out;
  out.reserve(256 + n * 100);
  out.append("ITEM: TIMESTEP\n");
  append_integer(out, timestep);
  out.append("\nITEM: NUMBER OF ATOMS\n");
  append_integer(out, static_cast<std::int64_t>(n));
  out.append("\nITEM: BOX BOUNDS");
  for (const bool p : periodic) out.append(p ? " pp" : " ff");
  out.push_back('\n');
  for (Eigen::Index k = 0; k < 3; ++k) {
    append_number(out, lower[k]);
    out.push_back(' ');
    append_number(out, upper[k]);
    out.push_back('\n');
  }
  out.append("ITEM: ATOMS id type x y z radius\n");
  for (std::size_t i = 0; i < n; ++i) {
    append_integer(out, packing.id[i]);
    out.push_back(' ');
    append_integer(out, static_cast<std::int64_t>(packing.species[i]) + 1);
    for (Eigen::Index k = 0; k < 3; ++k) {
      out.push_back(' ');
      append_number(out, packing.x[i][k]);
    }
    out.push_back(' ');
    append_number(out, packing.r[i]);
    out.push_back('\n');
  }
  return out;
}

void write_lammps_dump(const std::filesystem::path& path, const Packing& packing,
                       std::int64_t timestep) {
  write_file_atomic(path, packing_to_dump(packing, timestep));
}

}  // namespace beadpack
