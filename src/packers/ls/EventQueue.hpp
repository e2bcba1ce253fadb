// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The event calendar of the ls packer: one pending event per particle (Donev, Torquato &
// Stillinger 2005, J. Comput. Phys. 202:737, doi:10.1016/j.jcp.2004.08.014, §4), kept in an
// indexed binary min-heap, so the next event is found in O(1) and a particle's event is
// changed in O(log N). Measured and not kept (experiments/ls-notes.md): a 4-ary heap, a
// bottom-up sift-down, a branch-free one (slower: the branches let the CPU fetch the next
// level ahead). Stale events are not removed: the packer checks them when they come up
// (lazy invalidation) and predicts that particle again.

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace beadpack {

/// Indexed binary min-heap of one time per id (ids 0..n−1). Ties are broken by the smaller
/// id, so the order depends only on the keys, never on the history of updates.
class EventQueue {
 public:
  EventQueue() = default;
  /// `n` ids, every time +∞.
  explicit EventQueue(std::size_t n);

  /// Replaces every time at once (O(n) heapify); `times.size()` ids.
  void assign(std::span<const double> times);
  /// Sets the time of `id` (up or down).
  void update(std::uint32_t id, double time) {
    std::uint32_t pos = m_pos[id];
    const double old = m_heap[pos].time;
    m_heap[pos].time = time;
    if (time < old) {
      sift_up(pos);
    } else {
      sift_down(pos);
    }
  }
  /// The id with the earliest time.
  std::uint32_t top() const { return m_heap[0].id; }
  double top_time() const { return m_heap[0].time; }
  /// The current time of `id`.
  double time(std::uint32_t id) const { return m_heap[m_pos[id]].time; }
  std::size_t size() const { return m_heap.size(); }
  bool empty() const { return m_heap.empty(); }

  /// Checks the heap order and the index (for tests).
  bool valid() const;

 private:
  struct Node {
    double time;
    std::uint32_t id;
  };
  static constexpr std::uint32_t arity = 2;
  static bool before(const Node& a, const Node& b) {
    return a.time < b.time || (a.time == b.time && a.id < b.id);
  }
  void sift_up(std::uint32_t pos);
  void sift_down(std::uint32_t pos);

  std::vector<Node> m_heap;          // heap order
  std::vector<std::uint32_t> m_pos;  // id → position in m_heap
};

}  // namespace beadpack
