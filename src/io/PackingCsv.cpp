// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "io/PackingCsv.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "core/Errors.hpp"
#include "io/AtomicFile.hpp"
#include "io/PackingFile.hpp"

namespace beadpack {

namespace {

using namespace packing_text;

constexpr std::string_view kHeader = "id,species,x,y,z,r";

/// Splits at commas; each field is trimmed and a "quoted" field loses its quotes.
void split_csv(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    auto field = trim(line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
      field = field.substr(1, field.size() - 2);
    fields.push_back(field);
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

bool skipped(std::string_view line) {
  const auto text = trim(line);
  return text.empty() || text.front() == '#';
}

enum Column { kId, kSpecies, kX, kY, kZ, kRadius, kColumns };
constexpr std::array<std::string_view, kColumns> kNames{"id", "species", "x", "y", "z", "r"};

}  // namespace

Packing read_packing_csv(const std::filesystem::path& path) {
  TextFile file(path);
  std::string_view line;
  bool have_header = false;
  while (file.next_line(line)) {
    if (!skipped(line)) {
      have_header = true;
      break;
    }
  }
  if (!have_header)
    file.fail_file("empty file: a packing CSV starts with the header '" + std::string(kHeader) +
                   "'");

  // Map the header's columns; a diameter column stands in for r.
  std::vector<std::string_view> fields;
  split_csv(line, fields);
  std::array<std::size_t, kColumns> where{};
  where.fill(std::numeric_limits<std::size_t>::max());
  bool radius_is_diameter = false;
  for (std::size_t c = 0; c < fields.size(); ++c) {
    auto name = fields[c];
    int column = -1;
    for (int k = 0; k < kColumns; ++k) {
      if (name == kNames[static_cast<std::size_t>(k)]) column = k;
    }
    if (name == "radius") column = kRadius;
    if (name == "diameter") {
      column = kRadius;
      radius_is_diameter = true;
    }
    if (column < 0) continue;  // an extra column: ignored
    auto& slot = where[static_cast<std::size_t>(column)];
    if (slot != std::numeric_limits<std::size_t>::max()) {
      file.fail("the header names column " + quote_token(name) +
                " twice (or both r and diameter); expected '" + std::string(kHeader) + "'");
    }
    slot = c;
  }
  for (int k = 0; k < kColumns; ++k) {
    if (where[static_cast<std::size_t>(k)] == std::numeric_limits<std::size_t>::max()) {
      file.fail("the header " + quote_token(trim(line)) + " has no column '" +
                std::string(kNames[static_cast<std::size_t>(k)]) +
                "': a packing CSV starts with the header '" + std::string(kHeader) + "'");
    }
  }
  const std::size_t column_count = fields.size();
  const std::int64_t header_line = file.line_number();
  const auto radius_name =
      radius_is_diameter ? std::string("diameter") : std::string(kNames[kRadius]);

  Packing packing;
  // A line holds at least one character per field plus its separator: bound the reservation
  // by the file size, never by anything the file claims.
  packing.reserve(file.remaining() / (2 * column_count));
  std::vector<std::int64_t> lines;
  lines.reserve(file.remaining() / (2 * column_count));
  std::map<std::string, std::uint16_t, std::less<>> species_index;
  std::string_view last_name;
  std::uint16_t last_species = 0;

  const auto number = [&](std::string_view token, int column) {
    const auto value = parse_finite(token);
    if (!value) {
      file.fail("column '" +
                (column == kRadius ? radius_name
                                   : std::string(kNames[static_cast<std::size_t>(column)])) +
                "': " + quote_token(token) + " is not a finite number");
    }
    return *value;
  };

  while (file.next_line(line)) {
    if (skipped(line)) continue;
    split_csv(line, fields);
    if (fields.size() != column_count) {
      file.fail("has " + std::to_string(fields.size()) + " fields, the header (line " +
                std::to_string(header_line) + ") has " + std::to_string(column_count));
    }
    const auto id_text = fields[where[kId]];
    const auto id = parse_integer(id_text);
    if (!id) file.fail("column 'id': " + quote_token(id_text) + " is not an integer");
    const auto name = fields[where[kSpecies]];
    if (name.empty()) file.fail("column 'species' is empty: every sphere needs a species name");
    std::uint16_t species = last_species;
    if (name != last_name || last_name.empty()) {
      auto found = species_index.find(name);
      if (found == species_index.end()) {
        if (species_index.size() > std::numeric_limits<std::uint16_t>::max()) {
          file.fail("more than 65536 species names: not a packing");
        }
        found = species_index
                    .emplace(std::string(name), static_cast<std::uint16_t>(species_index.size()))
                    .first;
        packing.species_names.emplace_back(name);
      }
      species = found->second;
      last_name = name;
      last_species = species;
    }
    const Vec3 centre(number(fields[where[kX]], kX), number(fields[where[kY]], kY),
                      number(fields[where[kZ]], kZ));
    double radius = number(fields[where[kRadius]], kRadius);
    if (radius_is_diameter) radius *= 0.5;
    if (!(radius > 0.0)) {
      file.fail("column '" + radius_name + "': " + quote_token(fields[where[kRadius]]) +
                " must be > 0 (metres)");
    }
    packing.id.push_back(*id);
    packing.x.push_back(centre);
    packing.r.push_back(radius);
    packing.species.push_back(species);
    lines.push_back(file.line_number());
  }
  check_unique_ids(file, packing.id, lines);
  return packing;
}

std::string packing_to_csv(const Packing& packing) {
  const std::size_t n = packing.size();
  if (packing.r.size() != n || packing.id.size() != n || packing.species.size() != n) {
    throw std::invalid_argument("packing_to_csv: the packing's arrays differ in length");
  }
  for (const auto& name : packing.species_names) {
    const bool bad_byte = name.find_first_of(",\"\n\r\t") != std::string::npos ||
                          std::any_of(name.begin(), name.end(),
                                      [](char c) { return static_cast<unsigned char>(c) < 0x20; });
    if (name.empty() || bad_byte || trim(name) != name) {
      throw InputError(
          "species name " + quote_token(name) +
          " cannot be written to a packing CSV: names must be non-empty, without commas, "
          "quotes, control characters or leading/trailing blanks");
    }
  }
  std::string out;
  // About 24 characters per coordinate: reserve once, not per line.
  out.reserve(32 + n * 96);
  out.append(kHeader).push_back('\n');
  for (std::size_t i = 0; i < n; ++i) {
    if (packing.species[i] >= packing.species_names.size()) {
      throw std::invalid_argument("packing_to_csv: sphere " + std::to_string(i) +
                                  " has species index " + std::to_string(packing.species[i]) +
                                  " but only " + std::to_string(packing.species_names.size()) +
                                  " species names");
    }
    append_integer(out, packing.id[i]);
    out.push_back(',');
    out.append(packing.species_names[packing.species[i]]);
    for (int k = 0; k < 3; ++k) {
      out.push_back(',');
      append_number(out, packing.x[i][k]);
    }
    out.push_back(',');
    append_number(out, packing.r[i]);
    out.push_back('\n');
  }
  return out;
}

void write_packing_csv(const std::filesystem::path& path, const Packing& packing) {
  write_file_atomic(path, packing_to_csv(packing));
}

}  // namespace beadpack
