// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "neighbors/Domain.hpp"

namespace beadpack {

Domain Domain::of(const Container& container, double headroom) {
  Domain d;
  d.lower = container.lower();
  d.upper = container.upper();
  d.upper.z() += headroom;
  if (container.shape == Container::Shape::Box) d.periodic = container.periodic;
  return d;
}

}  // namespace beadpack
