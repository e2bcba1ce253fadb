// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/Rng.hpp"
#include "packers/ls/EventQueue.hpp"

using namespace beadpack;

namespace {
// The oracle: the earliest time by linear scan, ties to the smaller id.
std::uint32_t brute_top(const std::vector<double>& t) {
  std::uint32_t best = 0;
  for (std::uint32_t i = 1; i < t.size(); ++i) {
    if (t[i] < t[best]) best = i;
  }
  return best;
}
// The second in that order: the earliest of the others.
std::uint32_t brute_runner_up(const std::vector<double>& t) {
  const std::uint32_t top = brute_top(t);
  std::uint32_t best = top == 0 ? 1 : 0;
  for (std::uint32_t i = 0; i < t.size(); ++i) {
    if (i != top && t[i] < t[best]) best = i;
  }
  return best;
}
}  // namespace

TEST_CASE("event queue: a new queue holds every id at +infinity", "[ls][queue]") {
  EventQueue q(5);
  REQUIRE(q.size() == 5);
  REQUIRE(q.top_time() == std::numeric_limits<double>::infinity());
  REQUIRE(q.top() == 0);  // ties go to the smaller id
  q.update(3, 1.0);
  REQUIRE(q.top() == 3);
  REQUIRE(q.time(3) == 1.0);
  REQUIRE(q.runner_up() == 0);
  const EventQueue single(1);
  REQUIRE(single.runner_up() >= single.size());  // no other id
}

TEST_CASE("event queue agrees with a linear scan under random updates", "[ls][queue]") {
  Rng rng(2026);
  const std::size_t n = 257;  // not a power of two: the last level is partly filled
  std::vector<double> t(n);
  for (auto& x : t) x = rng.uniform();
  EventQueue q;
  q.assign(t);
  REQUIRE(q.valid());
  for (int step = 0; step < 20000; ++step) {
    REQUIRE(q.top() == brute_top(t));
    REQUIRE(q.top_time() == t[q.top()]);
    REQUIRE(q.runner_up() == brute_runner_up(t));
    // The event loop's pattern: the top moves later, a few others move earlier or later;
    // times are drawn from a coarse set so that ties occur.
    const std::uint32_t top = q.top();
    t[top] += 0.01 * static_cast<double>(rng.below(50));
    q.update(top, t[top]);
    const auto other = static_cast<std::uint32_t>(rng.below(n));
    // (event times are never below 0: the queue orders the times' bits)
    t[other] = std::max(0.0, t[top] - 0.01 * static_cast<double>(rng.below(10)));
    q.update(other, t[other]);
    if (step % 1000 == 0) REQUIRE(q.valid());
  }
  REQUIRE(q.valid());
}

TEST_CASE("event queue: the order depends only on the times (ties by id)", "[ls][queue]") {
  EventQueue a(4);
  EventQueue b(4);
  // The same final times reached through different histories.
  a.update(2, 5.0);
  a.update(1, 5.0);
  a.update(0, 7.0);
  a.update(3, 9.0);
  b.update(3, 9.0);
  b.update(0, 1.0);
  b.update(0, 7.0);
  b.update(1, 5.0);
  b.update(2, 5.0);
  for (int k = 0; k < 4; ++k) {
    REQUIRE(a.top() == b.top());
    const std::uint32_t id = a.top();
    a.update(id, 100.0 + k);
    b.update(id, 100.0 + k);
  }
}

TEST_CASE("event queue: zero, +infinity and a negative time", "[ls][queue]") {
  // The queue compares the times' IEEE bits, valid from +0 up: −0 must count as +0, +∞ as
  // the latest, and a negative time (never an event time) is refused by assign.
  EventQueue q(3);
  q.update(2, -0.0);
  q.update(1, 0.0);
  REQUIRE(q.top() == 1);  // equal times: the smaller id
  q.update(1, std::numeric_limits<double>::infinity());
  REQUIRE(q.top() == 2);
  REQUIRE(q.top_time() == 0.0);
  REQUIRE(q.valid());
  const std::vector<double> bad{0.5, -1e-300, 2.0};
  REQUIRE_THROWS_AS(q.assign(bad), std::logic_error);
}
