// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "packers/ls/EventQueue.hpp"

#include <algorithm>
#include <stdexcept>

namespace beadpack {

EventQueue::EventQueue(std::size_t n) : m_size(n) {
  while (m_leaves < n) m_leaves *= 2;
  m_tree.assign(2 * m_leaves, padding());
  for (std::size_t i = 0; i < n; ++i) {
    m_tree[m_leaves + i] =
        key(std::numeric_limits<double>::infinity(), static_cast<std::uint32_t>(i));
  }
  build();
}

void EventQueue::assign(std::span<const double> times) {
  if (times.size() != m_size || m_tree.empty()) *this = EventQueue(times.size());
  for (std::size_t i = 0; i < m_size; ++i) {
    // The integer order is the time order only from +0 up (EventQueue.hpp).
    if (!(times[i] >= 0.0))
      throw std::logic_error("EventQueue: an event time below 0 or not a number");
    m_tree[m_leaves + i] = key(times[i], static_cast<std::uint32_t>(i));
  }
  build();
}

void EventQueue::build() {
  for (std::size_t k = m_leaves; k-- > 1;) m_tree[k] = std::min(m_tree[2 * k], m_tree[2 * k + 1]);
}

bool EventQueue::valid() const {
  if (m_tree.size() != 2 * m_leaves || m_leaves < m_size) return false;
  for (std::size_t i = 0; i < m_leaves; ++i) {
    const Key leaf = m_tree[m_leaves + i];
    if (i < m_size ? (id_of(leaf) != i || !(time_of(leaf) >= 0.0)) : leaf != padding())
      return false;
  }
  for (std::size_t k = 1; k < m_leaves; ++k) {
    if (m_tree[k] != std::min(m_tree[2 * k], m_tree[2 * k + 1])) return false;
  }
  return true;
}

}  // namespace beadpack
