// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Section pictures: plain SVG 1.1 (a clip path, circles, a rectangle, text), which every
// browser and vector editor reads.
#include "io/SectionSvg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace beadpack {

namespace {

// matplotlib's tab10, so scripts/plot.py's PNG shows the species in the same colours.
constexpr std::array<const char*, 10> palette{"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                              "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                                              "#bcbd22", "#17becf"};

std::string fixed(double v, int decimals) {
  std::array<char, 64> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.*f", decimals, v);
  return buffer.data();
}

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string species_label(const std::vector<std::string>& names, std::size_t s) {
  return s < names.size() ? names[s] : std::to_string(s + 1);
}

std::size_t species_count(const Section& section, const std::vector<std::string>& names) {
  std::size_t n = names.size();
  for (const auto& c : section.circles) n = std::max<std::size_t>(n, c.species + 1u);
  return std::max<std::size_t>(n, 1);
}

// The longest 1, 2 or 5 × 10^k mm not above a quarter of the plane's width.
double scale_bar_mm(double width_mm) {
  const double target = 0.25 * width_mm;
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  for (const double m : {5.0, 2.0, 1.0})
    if (m * decade <= target) return m * decade;
  return decade;
}

}  // namespace

std::string section_title(const Section& s) {
  const double mm = 1e3;
  std::string where;
  if (s.axis == Section::Axis::Z) {
    where = "z = " + fixed(s.position * mm, 3) + " mm (" + fixed(s.position / s.fill_height, 3) +
            " of the fill height " + fixed(s.fill_height * mm, 3) + " mm)";
  } else {
    where = "x = " + fixed(s.position * mm, 3) + " mm (vertical, up to the fill height " +
            fixed(s.fill_height * mm, 3) + " mm)";
  }
  return where + ": area fraction " + fixed(s.area_fraction, 4);
}

std::string section_svg(const Section& s, const std::vector<std::string>& names) {
  const double width = s.u_hi - s.u_lo;
  const double height = s.v_hi - s.v_lo;
  // The plane fills at most 560 × 560 px; the title above, the legend right, the bar below.
  const double scale = 560.0 / std::max(width, height);
  const double left = 20.0, top = 50.0, legend = 190.0, bottom = 60.0;
  const double plane_w = width * scale, plane_h = height * scale;
  const double total_w = std::max(left + plane_w + legend, 640.0);
  const double total_h = top + plane_h + bottom;
  auto px_u = [&](double u) { return fixed(left + (u - s.u_lo) * scale, 3); };
  auto px_v = [&](double v) { return fixed(top + (s.v_hi - v) * scale, 3); };

  std::ostringstream out;
  out << "<?xml version='1.0' encoding='UTF-8'?>\n"
      << "<svg xmlns='http://www.w3.org/2000/svg' version='1.1' width='" << fixed(total_w, 0)
      << "' height='" << fixed(total_h, 0) << "' viewBox='0 0 " << fixed(total_w, 0) << " "
      << fixed(total_h, 0) << "' font-family='sans-serif'>\n"
      << "<title>" << escaped(section_title(s)) << "</title>\n"
      << "<rect x='0' y='0' width='100%' height='100%' fill='white'/>\n";
  std::string outline;
  if (s.circular) {
    outline = "cx='" + px_u(0.0) + "' cy='" + px_v(0.0) + "' r='" +
              fixed(s.outline_radius * scale, 3) + "'";
  } else {
    outline = "x='" + px_u(s.u_lo) + "' y='" + px_v(s.v_hi) + "' width='" + fixed(plane_w, 3) +
              "' height='" + fixed(plane_h, 3) + "'";
  }
  const std::string shape = s.circular ? "circle" : "rect";
  out << "<defs><clipPath id='vessel-clip'><" << shape << " " << outline << "/></clipPath></defs>\n"
      << "<g clip-path='url(#vessel-clip)' stroke='black' stroke-width='0.3'>\n";
  // A species' colour is its name's rank among the names, not its index: a packing file
  // lists species as they first appear, so sections of two packings (or of two heights)
  // would otherwise swap colours. scripts/plot.py colours the same way.
  const std::size_t species = species_count(s, names);
  std::vector<std::size_t> colour(species);
  for (std::size_t k = 0; k < species; ++k) {
    colour[k] = 0;
    for (std::size_t j = 0; j < species; ++j)
      if (species_label(names, j) < species_label(names, k)) ++colour[k];
  }
  for (const SectionCircle& c : s.circles) {
    out << "<circle class='bead' cx='" << px_u(c.u) << "' cy='" << px_v(c.v) << "' r='"
        << fixed(c.radius * scale, 3) << "' fill='" << palette[colour[c.species] % palette.size()]
        << "'/>\n";
  }
  out << "</g>\n<" << shape << " class='vessel' " << outline
      << " fill='none' stroke='black' stroke-width='1.5'/>\n";

  out << "<text x='" << fixed(left, 0) << "' y='30' font-size='14'>" << escaped(section_title(s))
      << "</text>\n";
  // Legend: swatches are squares, so that the circles in the file are the beads and the
  // vessel only.
  std::vector<std::size_t> per_species(species, 0);
  for (const auto& c : s.circles) ++per_species[c.species];
  const double legend_x = left + plane_w + 20.0;
  for (std::size_t k = 0; k < species; ++k) {
    const double y = top + 10.0 + 22.0 * static_cast<double>(k);
    out << "<rect x='" << fixed(legend_x, 1) << "' y='" << fixed(y, 1)
        << "' width='14' height='14' fill='" << palette[colour[k] % palette.size()]
        << "' stroke='black' stroke-width='0.5'/>\n"
        << "<text x='" << fixed(legend_x + 20.0, 1) << "' y='" << fixed(y + 12.0, 1)
        << "' font-size='12'>" << escaped(species_label(names, k)) << " (" << per_species[k]
        << " circles)</text>\n";
  }
  const double bar_mm = scale_bar_mm(width * 1e3);
  const double bar_px = bar_mm * 1e-3 * scale;
  const double bar_y = top + plane_h + 30.0;
  out << "<line x1='" << fixed(left, 1) << "' y1='" << fixed(bar_y, 1) << "' x2='"
      << fixed(left + bar_px, 3) << "' y2='" << fixed(bar_y, 1)
      << "' stroke='black' stroke-width='3'/>\n"
      << "<text x='" << fixed(left + bar_px + 8.0, 1) << "' y='" << fixed(bar_y + 5.0, 1)
      << "' font-size='12'>" << nlohmann::json(bar_mm).dump() << " mm</text>\n"
      << "</svg>\n";
  return out.str();
}

nlohmann::json section_json(const Section& s, const std::vector<std::string>& names) {
  using nlohmann::json;
  const bool z = s.axis == Section::Axis::Z;
  json outline =
      s.circular ? json{{"shape", "circle"}, {"radius", s.outline_radius}}
                 : json{{"shape", "rectangle"}, {"u", {s.u_lo, s.u_hi}}, {"v", {s.v_lo, s.v_hi}}};
  json u = json::array();
  json v = json::array();
  json r = json::array();
  json species = json::array();
  json index = json::array();
  for (const SectionCircle& c : s.circles) {
    u.push_back(c.u);
    v.push_back(c.v);
    r.push_back(c.radius);
    species.push_back(c.species);
    index.push_back(c.index);
  }
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < species_count(s, names); ++k)
    labels.push_back(species_label(names, k));
  return {{"axis", z ? "z" : "x"},
          {"position", s.position},
          {"fill_height", s.fill_height},
          {"fractional_position", z ? json(s.position / s.fill_height) : json(nullptr)},
          {"u_axis", z ? "x" : "y"},
          {"v_axis", z ? "y" : "z"},
          {"plane_area", s.plane_area},
          {"solid_area", s.solid_area},
          {"area_fraction", s.area_fraction},
          {"outline", outline},
          {"bounds", {{"u", {s.u_lo, s.u_hi}}, {"v", {s.v_lo, s.v_hi}}}},
          {"species", labels},
          {"title", section_title(s)},
          {"circles", {{"u", u}, {"v", v}, {"r", r}, {"species", species}, {"index", index}}}};
}

}  // namespace beadpack
