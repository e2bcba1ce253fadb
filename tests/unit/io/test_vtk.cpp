// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <charconv>
#include <map>
#include <sstream>

#include "io/Vtk.hpp"
#include "support/Files.hpp"
#include "unit/io/IoTestSupport.hpp"

using namespace beadpack;

namespace {

/// What a legacy VTK POLYDATA reader sees: the points, the vertex cells and the point scalars.
struct VtkPolyData {
  std::string version, title, encoding, dataset;
  std::vector<double> points;            // 3 per point
  std::vector<std::vector<long>> cells;  // VERTICES
  std::map<std::string, std::pair<std::string, std::vector<double>>>
      scalars;  // name -> (type, values)
};

/// The next whitespace-separated word; the stream must have one.
std::string next_word(std::istream& in) {
  std::string word;
  const bool read = static_cast<bool>(in >> word);
  REQUIRE(read);
  return word;
}

double number(const std::string& token) {
  double value = 0.0;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  REQUIRE(result.ec == std::errc());
  REQUIRE(result.ptr == token.data() + token.size());
  return value;
}

/// A strict reader of the subset the writer uses, following the legacy format's grammar:
/// keywords and counts must match, and nothing may follow the last section.
VtkPolyData parse_vtk(const std::string& text) {
  std::istringstream in(text);
  VtkPolyData vtk;
  std::getline(in, vtk.version);
  std::getline(in, vtk.title);
  std::getline(in, vtk.encoding);
  std::getline(in, vtk.dataset);
  std::string word;
  std::size_t n = 0;
  REQUIRE(next_word(in) == "POINTS");
  in >> n >> word;
  REQUIRE(word == "double");
  vtk.points.resize(3 * n);
  for (auto& v : vtk.points) v = number(next_word(in));
  std::size_t cells = 0, size = 0;
  REQUIRE(next_word(in) == "VERTICES");
  in >> cells >> size;
  std::size_t used = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    const auto k = static_cast<long>(number(next_word(in)));
    std::vector<long> ids(static_cast<std::size_t>(k));
    for (auto& id : ids) id = static_cast<long>(number(next_word(in)));
    used += 1 + ids.size();
    vtk.cells.push_back(ids);
  }
  REQUIRE(used == size);  // the size field counts every integer of the section
  std::size_t point_data = 0;
  REQUIRE(next_word(in) == "POINT_DATA");
  in >> point_data;
  REQUIRE(point_data == n);
  while (in >> word) {
    REQUIRE(word == "SCALARS");
    std::string name, type, lookup, table;
    int components = 0;
    in >> name >> type >> components >> lookup >> table;
    REQUIRE(components == 1);
    REQUIRE(lookup == "LOOKUP_TABLE");
    REQUIRE(table == "default");
    auto& values = vtk.scalars[name];
    values.first = type;
    values.second.resize(point_data);
    for (auto& v : values.second) v = number(next_word(in));
  }
  return vtk;
}

}  // namespace

TEST_CASE("VTK: legacy POLYDATA that a reader parses back to the same spheres", "[io]") {
  test::files::TempDir dir;
  Packing p = test::random_packing(99, 300);
  p.species_names = {"L", "S"};
  write_vtk(dir / "p.vtk", p);
  const auto text = test::files::read_text(dir / "p.vtk");
  const VtkPolyData vtk = parse_vtk(text);
  CHECK(vtk.version == "# vtk DataFile Version 3.0");
  CHECK(vtk.title.size() <= 255);
  CHECK(vtk.title.find("0=L 1=S") != std::string::npos);
  CHECK(vtk.encoding == "ASCII");
  CHECK(vtk.dataset == "DATASET POLYDATA");
  REQUIRE(vtk.points.size() == 3 * p.size());
  REQUIRE(vtk.cells.size() == p.size());
  REQUIRE(vtk.scalars.size() == 3);
  CHECK(vtk.scalars.at("radius").first == "double");
  CHECK(vtk.scalars.at("diameter").first == "double");
  CHECK(vtk.scalars.at("species").first == "int");
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(vtk.cells[i] == std::vector<long>{static_cast<long>(i)});  // one vertex per point
    for (int k = 0; k < 3; ++k)
      CHECK(test::same_bits(vtk.points[3 * i + static_cast<std::size_t>(k)], p.x[i][k]));
    CHECK(test::same_bits(vtk.scalars.at("radius").second[i], p.r[i]));
    CHECK(test::same_bits(vtk.scalars.at("diameter").second[i], 2 * p.r[i]));  // doubling is exact
    CHECK(vtk.scalars.at("species").second[i] == p.species[i]);
  }
}

TEST_CASE("VTK: an empty packing and a long, odd title stay well-formed", "[io]") {
  test::files::TempDir dir;
  Packing p;
  for (int s = 0; s < 60; ++s) p.species_names.push_back("species\n" + std::to_string(s));
  write_vtk(dir / "e.vtk", p);
  const VtkPolyData vtk = parse_vtk(test::files::read_text(dir / "e.vtk"));
  CHECK(vtk.title.size() == 255);
  CHECK(vtk.title.find('\n') == std::string::npos);
  CHECK(vtk.points.empty());
  CHECK(vtk.cells.empty());
  CHECK(vtk.scalars.size() == 3);
}
