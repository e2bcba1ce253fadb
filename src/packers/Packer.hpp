// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "core/Packing.hpp"
#include "core/Progress.hpp"
#include "scene/Scene.hpp"

namespace beadpack {

/// The three ways of packing one scene.
enum class Method { Dem, Deposition, Ls };

/// "dem", "deposition", "ls".
std::string_view method_name(Method method);
/// The method called `name`; InputError (listing the allowed names) otherwise.
Method parse_method(std::string_view name);

/// One figure of a run (run.json writes them in order, under their key).
using FigureValue = std::variant<std::int64_t, double, std::string, bool>;
struct Figure {
  std::string key;
  FigureValue value;
};

/// What a run reports besides the packing: wall time, work done and the method's own health
/// figures. The keys of `figures` are those of DESIGN.md's run.json section for the method
/// (dem: steps, dt, particle_steps_per_s, kinetic_energy, ...).
struct RunInfo {
  std::string method;
  double wall_s = 0.0;
  double packing_fraction = 0.0;  ///< the method's own figure
  double max_overlap_rel = 0.0;   ///< largest pair overlap over the smaller diameter, at the end
  std::int64_t particles_lost = 0;
  std::vector<Figure> figures;

  /// Sets (or replaces) the figure under `key`, keeping first-set order.
  void set(std::string key, FigureValue value) {
    for (auto& f : figures) {
      if (f.key == key) {
        f.value = std::move(value);
        return;
      }
    }
    figures.push_back({std::move(key), std::move(value)});
  }
  /// The figure under `key`, if any.
  const FigureValue* find(std::string_view key) const {
    for (const auto& f : figures) {
      if (f.key == key) return &f.value;
    }
    return nullptr;
  }
};

struct RunResult {
  Packing packing;
  RunInfo info;
};

/// Options of one run that are not part of the scene.
struct RunOptions {
  const Packing* start = nullptr;  ///< ls: start from this packing (`--from`) instead of at random
};

/// The one factory: runs `method` on `scene`. A switch over the enum, so adding a method does
/// not compile (-Werror=switch) until every case is handled.
RunResult run_method(Method method, const Scene& scene, std::uint64_t seed, Progress& progress,
                     const RunOptions& options = {});

}  // namespace beadpack
