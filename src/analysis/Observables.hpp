// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// Which observables one analysis computes: `[analysis] observables` when the scene names
// them, otherwise every cheap one, so a regression test of one metric does not pay for all.

#include <array>
#include <cstddef>

#include "scene/EnumNames.hpp"
#include "scene/Scene.hpp"

namespace beadpack {

/// Above this many spheres the default set leaves out the observables whose cost is not
/// linear-and-small (tessellation, permeability): the budget for a default report of
/// 10^6 spheres is 3x the 4.7 s the report took before them.
inline constexpr std::size_t costly_observables_limit = 200'000;

class ObservableSet {
 public:
  static ObservableSet of(const AnalysisSettings& settings, std::size_t particles) {
    ObservableSet set;
    if (settings.observables) {
      for (const Observable o : *settings.observables) set.m_on[index(o)] = true;
      return set;
    }
    for (const auto& [o, name] : observable_names)
      set.m_on[index(o)] = particles < costly_observables_limit || !costly(o);
    return set;
  }
  bool operator()(Observable o) const { return m_on[index(o)]; }
  void turn_off(Observable o) { m_on[index(o)] = false; }

  /// Left out of the default set above `costly_observables_limit` spheres.
  static constexpr bool costly(Observable o) {
    return o == Observable::Tessellation || o == Observable::Permeability;
  }

 private:
  static constexpr std::size_t index(Observable o) { return static_cast<std::size_t>(o); }
  std::array<bool, observable_names.size()> m_on{};
};

}  // namespace beadpack
