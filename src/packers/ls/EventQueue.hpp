// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The event calendar of the ls packer: one pending event per particle (Donev, Torquato &
// Stillinger 2005, J. Comput. Phys. 202:737, doi:10.1016/j.jcp.2004.08.014, §4), kept in a
// tournament tree (a complete binary tree whose leaves are the particles and whose every
// inner node holds the earlier of its two children, as in DynamO's complete-binary-tree
// sorter; on event calendars for molecular dynamics see Rapaport 1980, J. Comput. Phys.
// 34:184). The next event is the
// root, O(1); changing a particle's event replays the matches on its leaf's path to the
// root, O(log N).
//
// A tournament tree rather than a heap: its path is fixed by the leaf, so an update has no
// data-dependent branch (measured in experiments/ls-notes.md, "Moved from code comments").
// Stale events are not removed: the packer checks them when they come up (lazy
// invalidation) and predicts that particle again.

#include <bit>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/LargeArray.hpp"

namespace beadpack {

/// One time per id (ids 0..n−1), the earliest on top. Ties are broken by the smaller id, so
/// the order depends only on the times, never on the history of updates.
class EventQueue {
 public:
  EventQueue() = default;
  /// `n` ids, every time +∞.
  explicit EventQueue(std::size_t n);

  /// Replaces every time at once (O(n)); `times.size()` ids.
  void assign(std::span<const double> times);
  /// Sets the time of `id` (up or down); `time` ≥ 0 (an event time: now + τ, both ≥ 0).
  void update(std::uint32_t id, double time) {
    // The winner climbs in registers: the siblings' addresses are known from the start, so
    // their loads do not wait on the matches below.
    std::size_t node = m_leaves + id;
    Key winner = key(time, id);
    m_tree[node] = winner;
    while (node > 1) {
      const Key sibling = m_tree[node ^ 1];
      winner = sibling < winner ? sibling : winner;
      node >>= 1;
      m_tree[node] = winner;
    }
  }
  /// The id with the earliest time.
  std::uint32_t top() const { return id_of(m_tree[1]); }
  double top_time() const { return time_of(m_tree[1]); }
  /// The id that would be on top if the top's time were +∞ (the earliest of the others):
  /// the earliest of the siblings on the top's path, which is where every other id lost.
  /// An id ≥ size() when there is no other.
  std::uint32_t runner_up() const {
    std::size_t node = m_leaves + id_of(m_tree[1]);
    Key best = padding();
    while (node > 1) {
      const Key sibling = m_tree[node ^ 1];
      best = sibling < best ? sibling : best;
      node >>= 1;
    }
    return id_of(best);
  }
  /// The current time of `id`.
  double time(std::uint32_t id) const { return time_of(m_tree[m_leaves + id]); }
  std::size_t size() const { return m_size; }
  bool empty() const { return m_size == 0; }

  /// Checks every match of the tree (for tests).
  bool valid() const;

 private:
  // A node is one 96-bit integer, the time's bits above the id: for times ≥ +0 (and +∞)
  // the IEEE bits order as the numbers do, so one integer comparison orders by time and
  // breaks ties by the smaller id, and the match is a compare and a conditional move (a
  // branch on it would mispredict half the time; a double compare plus an id compare made
  // the chain up the tree twice as long).
  __extension__ using Key = unsigned __int128;
  static Key key(double time, std::uint32_t id) {
    return (static_cast<Key>(std::bit_cast<std::uint64_t>(time + 0.0)) << 32) |
           id;  // + 0.0: −0 → +0
  }
  static double time_of(Key k) {
    return std::bit_cast<double>(static_cast<std::uint64_t>(k >> 32));
  }
  static std::uint32_t id_of(Key k) { return static_cast<std::uint32_t>(k); }
  // A leaf past the last id: later than every id (it loses ties to every real id).
  static Key padding() { return key(std::numeric_limits<double>::infinity(), UINT32_MAX); }
  void build();

  std::size_t m_size = 0;    // ids
  std::size_t m_leaves = 1;  // a power of two ≥ m_size: leaf of id k at m_leaves + k
  LargeArray<Key> m_tree;    // [1] the root, [k] the earlier of [2k] and [2k+1]; [0] unused
};

}  // namespace beadpack
