// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "app/StartPacking.hpp"

#include <string>
#include <utility>
#include <vector>

#include "analysis/PackingCheck.hpp"
#include "core/Errors.hpp"
#include "core/Invariants.hpp"
#include "io/LammpsDump.hpp"
#include "io/PackingCsv.hpp"
#include "io/PackingFile.hpp"
#include "neighbors/Domain.hpp"

namespace beadpack::app {

Packing read_start_packing(const std::string& path, const Scene& scene) {
  const bool periodic_ls = scene.ls.boundary == LsSettings::Boundary::Periodic;
  Packing start;
  if (packing_format_of_file(path) == PackingFormat::LammpsDump) {
    std::vector<std::string> species_names;
    std::string listed;
    for (const auto& species : scene.species) {
      species_names.push_back(species.name);
      listed += (listed.empty() ? "" : ", ") + std::to_string(species_names.size()) + " = " +
                species.name;
    }
    LammpsDump frame;
    try {
      // Types are the scene's species in its order, as beadpack writes them (type = index + 1).
      frame = read_lammps_dump_frame(path, species_names);
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) +
                       " (--from reads dump type t as the scene's species t: " + listed + ")");
    }
    start = std::move(frame.packing);
    if (periodic_ls && frame.periodic[0] && frame.periodic[1] && frame.periodic[2]) {
      if (frame.triclinic) {
        throw InputError(
            "--from " + path +
            ": the dump's box is triclinic; ls.boundary = periodic needs a rectangular box");
      }
      const Vec3 length = frame.upper - frame.lower;
      const double diameter = 2.0 * start.max_radius();
      for (int a = 0; a < 3; ++a) {
        if (!(length[a] > diameter)) {
          throw InputError("--from " + path + ": the dump's periodic box is " +
                           format_value(length[a]) + " m along " + "xyz"[a] +
                           ", not wider than its largest sphere (" + format_value(diameter) +
                           " m)");
        }
      }
      start.container = Container::box(length, {true, true, true});
      // LAMMPS wraps atoms back into a periodic box only when it rebuilds its neighbor
      // lists, so a dump may hold atoms a little outside it: they are folded back.
      const Domain cell = Domain::of(start.container);
      for (Vec3& x : start.x) x = cell.wrap(x - frame.lower);
      return start;
    }
    return place_start_packing(std::move(start), scene, "--from " + path);
  }
  return place_start_packing(read_packing_csv(path), scene, "--from " + path);
}

Packing place_start_packing(Packing start, const Scene& scene, const std::string& origin,
                            bool keep_periodic_box) {
  check_species_in_scene(start, scene, origin);
  const bool periodic_ls = scene.ls.boundary == LsSettings::Boundary::Periodic;
  const auto& periodic = start.container.periodic;
  if (keep_periodic_box && periodic_ls && periodic[0] && periodic[1] && periodic[2]) return start;
  start.container = scene.container;
  if (periodic_ls) {
    try {
      check_packing(start, origin);
    } catch (const InputError& e) {
      throw InputError(
          std::string(e.what()) +
          "\n  (the start is placed in the scene's container; the box a periodic ls run "
          "picked is in the packing.dump it wrote, not in a CSV file: start from that "
          "packing.dump, or set container.size to the box)");
    }
  }
  return start;
}

void check_start_count(const Packing& start, const Scene& scene, const std::string& origin) {
  if (scene.composition.count && *scene.composition.count != start.size()) {
    throw InputError(origin + ": holds " + std::to_string(start.size()) +
                     " spheres, but the scene's composition.count is " +
                     std::to_string(*scene.composition.count) +
                     "; give --set composition.count=" + std::to_string(start.size()));
  }
}

}  // namespace beadpack::app
