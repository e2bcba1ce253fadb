// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <string>

#include "io/SectionSvg.hpp"

using namespace beadpack;
using Catch::Matchers::Contains;

namespace {
std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A 20 mm cylinder cut at half its 10 mm bed: three circles, two species.
Section three_circles() {
  Section s;
  s.axis = Section::Axis::Z;
  s.position = 0.005;
  s.fill_height = 0.01;
  s.circular = true;
  s.outline_radius = 0.01;
  s.u_lo = s.v_lo = -0.01;
  s.u_hi = s.v_hi = 0.01;
  s.plane_area = 3.14159e-4;
  s.solid_area = 1.5e-4;
  s.area_fraction = 0.61234;
  s.circles = {{0, 0.0, 0.0, 1e-3, 0}, {4, 0.004, 0.0, 0.5e-3, 1}, {7, -0.004, 0.002, 1e-3, 0}};
  return s;
}
}  // namespace

TEST_CASE("section SVG: a bead circle per cut, the vessel, legend, scale bar, title",
          "[io][section]") {
  const Section s = three_circles();
  const std::string svg = section_svg(s, {"L", "S&<>"});
  REQUIRE(count_of(svg, "<circle class='bead'") == 3);
  REQUIRE(count_of(svg, "<circle class='vessel'") == 1);
  // tab10's first two colours, by species.
  REQUIRE(count_of(svg, "fill='#1f77b4'/>") == 2);
  REQUIRE(count_of(svg, "fill='#ff7f0e'/>") == 1);
  // Names are escaped; the legend counts circles per species.
  CHECK_THAT(svg, Contains(">L (2 circles)<"));
  CHECK_THAT(svg, Contains(">S&amp;&lt;&gt; (1 circles)<"));
  // A 20 mm plane: a 5 mm bar (the longest 1-2-5 length up to a quarter of it).
  CHECK_THAT(svg, Contains(">5.0 mm</text>"));
  CHECK_THAT(svg, Contains("z = 5.000 mm (0.500 of the fill height 10.000 mm): area fraction "
                           "0.6123"));
  const nlohmann::json j = section_json(s, {"L", "S"});
  REQUIRE(j["circles"]["r"].size() == 3);
  REQUIRE(j["circles"]["index"][2] == 7);
  REQUIRE(j["outline"]["shape"] == "circle");
  REQUIRE(j["fractional_position"] == 0.5);
  REQUIRE(j["species"] == nlohmann::json({"L", "S"}));
}

TEST_CASE("section SVG: a vertical cut is a rectangle", "[io][section]") {
  Section s = three_circles();
  s.axis = Section::Axis::X;
  s.circular = false;
  s.v_lo = 0.0;
  s.v_hi = 0.01;
  const std::string svg = section_svg(s, {"L", "S"});
  REQUIRE(count_of(svg, "<rect class='vessel'") == 1);
  REQUIRE(count_of(svg, "class='vessel'") == 1);
  CHECK_THAT(svg, Contains("x = 5.000 mm (vertical"));
  REQUIRE(section_json(s, {"L", "S"})["fractional_position"].is_null());
}

TEST_CASE("section SVG: a species keeps its colour whatever its index", "[io][section]") {
  // A packing file lists species as they first appear: the same beads listed S first must
  // colour L and S as the file that lists L first does (by the name's rank, L before S).
  Section s = three_circles();
  for (auto& c : s.circles) c.species = 1 - c.species;  // L is now index 1
  const std::string svg = section_svg(s, {"S", "L"});
  REQUIRE(count_of(svg, "fill='#1f77b4'/>") == 2);  // the two L circles, as above
  REQUIRE(count_of(svg, "fill='#ff7f0e'/>") == 1);
  CHECK_THAT(svg, Contains(">L (2 circles)<"));
}
