// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "core/Packing.hpp"
#include "scene/Scene.hpp"

namespace beadpack::app {

/// The packing an ls run starts from (`beadpack run --from PATH`, Python's
/// `run(start=PATH)`), read and placed in the container it starts in. A periodic ls box is
/// the packer's own (its side comes from ls.initial_fraction), and only a LAMMPS dump carries
/// it: a dump periodic on all three axes, such as the packing.dump of a periodic run, is
/// continued in its box. Anything else starts in the scene's container (place_start_packing).
/// InputError names the file and what is wrong.
Packing read_start_packing(const std::string& path, const Scene& scene);

/// `start`, already read (Python's `run(start=packing)`), placed in the scene's container: its
/// species must be the scene's, and under ls.boundary = periodic it must fit the container,
/// or the way out is named. `keep_periodic_box`: a start that is periodic on all three axes
/// (a periodic run's dump) keeps its box under a periodic scene. `origin` names it in errors.
Packing place_start_packing(Packing start, const Scene& scene, const std::string& origin,
                            bool keep_periodic_box = false);

/// Refuses a start whose sphere count is not the scene's composition.count: run.json records
/// the scene with the packing, so the two must agree (the message names the --set to give).
void check_start_count(const Packing& start, const Scene& scene, const std::string& origin);

}  // namespace beadpack::app
