// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The one door to Boost.Graph: everything else in beadpack sees plain vectors.

#include <cstdint>
#include <span>
#include <vector>

namespace beadpack {

/// Connected components of an undirected graph.
struct ComponentLabels {
  std::vector<std::uint32_t> label;  ///< component of each node, 0 .. count − 1
  std::size_t count = 0;
};

/// Components of the graph on `nodes` vertices with edges (from[k], to[k]).
ComponentLabels connected_components(std::size_t nodes, std::span<const std::uint32_t> from,
                                     std::span<const std::uint32_t> to);

/// Which components wrap around a periodic axis. Edge k joins `from[k]` to the image of
/// `to[k]` shifted by `shift[k]` periods; a component wraps when it holds a cycle whose shifts
/// do not sum to 0 (it is connected to its own periodic image). One flag per component.
std::vector<std::uint8_t> wrapping_components(std::size_t nodes,
                                              std::span<const std::uint32_t> from,
                                              std::span<const std::uint32_t> to,
                                              std::span<const std::int32_t> shift,
                                              const ComponentLabels& components);

}  // namespace beadpack
