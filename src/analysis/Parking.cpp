// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
// Random sequential adsorption of equal caps on a sphere (parking number: Hassan et al., see
// ../shared/seed, §4.2, and the references there) with an exact saturation test, and the
// spherical-cap bound of L. Fejes Tóth (Lagerungen in der Ebene, auf der Kugel und im Raum,
// 1953).
//
// Small sphere centres live on the unit sphere (scaled R + r); two are compatible when their
// angular distance exceeds θ = 2 asin(r/(R + r)), i.e. when neither lies in the other's
// exclusion cap of angular radius θ. The sphere is saturated when the exclusion caps cover it:
// then the boundary of the uncovered set is empty, which holds exactly when every exclusion
// circle meets another and every meeting point of two circles lies inside a third cap. Near
// saturation the uncovered pieces are tiny; sampling the whole sphere would waste millions of
// draws on each, so once draws keep failing, proposals are drawn uniformly from small caps
// that provably contain every piece (each piece's boundary lies in the cap and the cap's
// antipode is covered), corrected to be uniform on their union: the process stays exactly
// RSA (each new centre uniform on the uncovered set), only faster.
#include "analysis/Parking.hpp"

#include <Eigen/Geometry>  // cross products
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

#include "analysis/Coordination.hpp"
#include "core/Rng.hpp"

namespace beadpack {

namespace {
constexpr double pi = std::numbers::pi;

Vec3 any_perpendicular(const Vec3& p) {
  const Vec3 t = std::abs(p.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  return p.cross(t).normalized();
}

Vec3 uniform_on_sphere(Rng& rng) {
  const double z = rng.uniform(-1.0, 1.0);
  const double phi = rng.uniform(0.0, 2.0 * pi);
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {s * std::cos(phi), s * std::sin(phi), z};
}

// A cap (centre, angular radius) that proposals are drawn from.
struct ProposalCap {
  Vec3 centre;
  double cos_radius = 1.0;
  double area = 0.0;
};

class Adsorption {
 public:
  explicit Adsorption(double exclusion) : m_cos(std::cos(exclusion)), m_sin(std::sin(exclusion)) {}

  // Uncovered by every exclusion cap except those of `skip_a`, `skip_b` (by a round-off margin).
  bool free(const Vec3& q, std::size_t skip_a = npos, std::size_t skip_b = npos) const {
    for (std::size_t k = 0; k < m_p.size(); ++k) {
      if (k == skip_a || k == skip_b) continue;
      if (q.dot(m_p[k]) >= m_cos - margin) return false;
    }
    return true;
  }
  void place(const Vec3& q) { m_p.push_back(q); }
  std::size_t count() const { return m_p.size(); }

  enum class State { Saturated, Open, Targeted };
  // Saturation test and, when pieces remain, the proposal caps that contain them all.
  State analyse(std::vector<ProposalCap>& caps) const;

 private:
  static constexpr std::size_t npos = ~std::size_t{0};
  static constexpr double margin = 1e-12;
  struct Vertex {
    Vec3 q;
    std::size_t circle[2];
  };
  Vec3 on_circle(std::size_t i, double t, const Vec3& e1, const Vec3& e2) const {
    return m_cos * m_p[i] + m_sin * (std::cos(t) * e1 + std::sin(t) * e2);
  }
  double m_cos;
  double m_sin;
  std::vector<Vec3> m_p;
};

Adsorption::State Adsorption::analyse(std::vector<ProposalCap>& caps) const {
  caps.clear();
  const std::size_t n = m_p.size();
  if (n == 0) return State::Open;
  std::vector<Vertex> free_vertices;
  std::vector<std::size_t> meetings(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double cg = m_p[i].dot(m_p[j]);
      // Circles of angular radius θ meet when their centres are less than 2θ apart.
      if (cg <= 2.0 * m_cos * m_cos - 1.0 || cg >= 1.0) continue;
      ++meetings[i];
      ++meetings[j];
      const double a = m_cos / (1.0 + cg);
      const Vec3 axis = m_p[i].cross(m_p[j]);
      const double c2 = (1.0 - 2.0 * a * a * (1.0 + cg)) / axis.squaredNorm();
      const double c = std::sqrt(std::max(0.0, c2));
      for (double sign : {-1.0, 1.0}) {
        const Vec3 q = (a * (m_p[i] + m_p[j]) + sign * c * axis).normalized();
        if (free(q, i, j)) free_vertices.push_back({q, {i, j}});
      }
    }
  }
  // A circle that meets no other has its whole rim uncovered (equal caps cannot contain one
  // another), so room is left; so it is when any meeting point is uncovered.
  if (std::any_of(meetings.begin(), meetings.end(), [](std::size_t m) { return m == 0; }))
    return State::Open;
  if (free_vertices.empty()) return State::Saturated;

  // Boundary arcs: along each circle, between consecutive free vertices, the arc is boundary
  // when its midpoint is uncovered; the arcs join the vertices into loops (union-find).
  const std::size_t nv = free_vertices.size();
  std::vector<std::size_t> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  struct Arc {
    std::size_t circle, vertex;
    double t0, t1;
    Vec3 e1, e2;
  };
  std::vector<Arc> arcs;
  std::vector<std::pair<double, std::size_t>> on;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 e1 = any_perpendicular(m_p[i]);
    const Vec3 e2 = m_p[i].cross(e1);
    on.clear();
    for (std::size_t v = 0; v < nv; ++v) {
      const auto& fv = free_vertices[v];
      if (fv.circle[0] != i && fv.circle[1] != i) continue;
      on.emplace_back(std::atan2(fv.q.dot(e2), fv.q.dot(e1)), v);
    }
    if (on.empty()) continue;
    std::sort(on.begin(), on.end());
    for (std::size_t k = 0; k < on.size(); ++k) {
      const double t0 = on[k].first;
      double t1 = k + 1 < on.size() ? on[k + 1].first : on[0].first + 2.0 * pi;
      if (t1 <= t0) t1 += 2.0 * pi;
      if (!free(on_circle(i, 0.5 * (t0 + t1), e1, e2), i)) continue;
      if (t1 - t0 > pi)
        return State::Open;  // a long arc: the containment argument needs short ones
      const std::size_t va = on[k].second;
      const std::size_t vb = on[(k + 1) % on.size()].second;
      parent[root(va)] = root(vb);
      arcs.push_back({i, va, t0, t1, e1, e2});
    }
  }
  // One proposal cap per loop, centred on one of its vertices, reaching its farthest arc point.
  std::vector<std::size_t> cap_of(nv, npos);
  for (std::size_t v = 0; v < nv; ++v) {
    const std::size_t r = root(v);
    if (cap_of[r] == npos) {
      cap_of[r] = caps.size();
      caps.push_back({free_vertices[v].q, 1.0, 0.0});
    }
  }
  for (const Arc& arc : arcs) {
    ProposalCap& cap = caps[cap_of[root(arc.vertex)]];
    // v·q(t) = A + B cos t + C sin t along the arc; its least value is the farthest point.
    const double a = m_cos * cap.centre.dot(m_p[arc.circle]);
    const double b = m_sin * cap.centre.dot(arc.e1);
    const double c = m_sin * cap.centre.dot(arc.e2);
    auto value = [&](double t) { return a + b * std::cos(t) + c * std::sin(t); };
    double least = std::min(value(arc.t0), value(arc.t1));
    double t_min = std::atan2(c, b) + pi;
    while (t_min < arc.t0) t_min += 2.0 * pi;
    while (t_min > arc.t0 + 2.0 * pi) t_min -= 2.0 * pi;
    if (t_min <= arc.t1) least = std::min(least, value(t_min));
    cap.cos_radius = std::min(cap.cos_radius, least);
  }
  for (ProposalCap& cap : caps) {
    cap.cos_radius = std::cos(std::acos(std::clamp(cap.cos_radius, -1.0, 1.0)) + 1e-9);
    // Containment needs a cap smaller than a hemisphere whose antipode is covered.
    if (cap.cos_radius <= 0.0 || free(-cap.centre)) {
      caps.clear();
      return State::Open;
    }
    cap.area = 2.0 * pi * (1.0 - cap.cos_radius);
  }
  return State::Targeted;
}

// A proposal uniform on the union of the caps: a cap by area, a point uniform in it, kept
// with probability 1 / (caps holding it). false: rejected, draw again.
bool propose(Rng& rng, const std::vector<ProposalCap>& caps, Vec3& q) {
  double total = 0.0;
  for (const auto& c : caps) total += c.area;
  double pick = rng.uniform() * total;
  std::size_t g = 0;
  while (g + 1 < caps.size() && pick >= caps[g].area) {
    pick -= caps[g].area;
    ++g;
  }
  const ProposalCap& cap = caps[g];
  const double cz = 1.0 - rng.uniform() * (1.0 - cap.cos_radius);
  const double phi = rng.uniform(0.0, 2.0 * pi);
  const double sz = std::sqrt(std::max(0.0, 1.0 - cz * cz));
  const Vec3 e1 = any_perpendicular(cap.centre);
  const Vec3 e2 = cap.centre.cross(e1);
  q = cz * cap.centre + sz * (std::cos(phi) * e1 + std::sin(phi) * e2);
  std::size_t holders = 0;
  for (const auto& c : caps) holders += q.dot(c.centre) >= c.cos_radius ? 1 : 0;
  return holders <= 1 || rng.uniform() * static_cast<double>(holders) < 1.0;
}

std::size_t one_trial(double exclusion, Rng& rng) {
  Adsorption rsa(exclusion);
  std::vector<ProposalCap> caps;
  bool targeted = false;
  std::size_t failures = 0;
  std::size_t patience = 256;
  // A hard stop far beyond any saturation seen (≈ 10^4 draws per sphere): never reached in
  // practice, it only keeps a pathological case from looping forever.
  const std::size_t max_draws = 200'000'000;
  for (std::size_t draw = 0; draw < max_draws; ++draw) {
    Vec3 q;
    if (targeted) {
      if (!propose(rng, caps, q)) continue;
    } else {
      q = uniform_on_sphere(rng);
    }
    if (rsa.free(q)) {
      rsa.place(q);
      failures = 0;
      if (targeted) {
        const auto state = rsa.analyse(caps);
        if (state == Adsorption::State::Saturated) break;
        targeted = state == Adsorption::State::Targeted;
      }
      continue;
    }
    if (targeted || ++failures < patience) continue;
    const auto state = rsa.analyse(caps);
    if (state == Adsorption::State::Saturated) break;
    targeted = state == Adsorption::State::Targeted;
    failures = 0;
    if (!targeted) patience *= 2;
  }
  return rsa.count();
}
}  // namespace

int fejes_toth_bound(double min_angle) {
  const double c = 1.0 + 2.0 * std::cos(min_angle);
  if (c <= 0.0) return 2;
  // θ ≤ arccos((cot²ω − 1)/2) ⇔ cot ω ≤ √(1 + 2 cos θ) ⇔ ω ≥ ω*, and ω_N = Nπ/(6(N − 2))
  // ≥ ω* ⇔ N ≤ 2k/(k − 1) with k = 6ω*/π.
  const double omega = std::atan(1.0 / std::sqrt(c));
  const double k = 6.0 * omega / pi;
  if (k <= 1.0) return std::numeric_limits<int>::max();
  const double n = 2.0 * k / (k - 1.0);
  if (n >= static_cast<double>(std::numeric_limits<int>::max()))
    return std::numeric_limits<int>::max();
  return std::max(2, static_cast<int>(std::floor(n + 1e-9)));
}

int parking_upper_bound(double size_ratio) {
  return fejes_toth_bound(2.0 * std::asin(1.0 / (1.0 + size_ratio)));
}

ParkingNumber random_parking_number(double size_ratio, int trials, std::uint64_t seed) {
  ParkingNumber p;
  p.trials = std::max(0, trials);
  if (p.trials == 0) return p;
  const double exclusion = 2.0 * std::asin(1.0 / (1.0 + size_ratio));
  std::vector<double> counts;
  for (int t = 0; t < p.trials; ++t) {
    Rng rng = Rng::stream(seed, Stream::Parking, static_cast<std::uint64_t>(t));
    counts.push_back(static_cast<double>(one_trial(exclusion, rng)));
  }
  const double mean = std::accumulate(counts.begin(), counts.end(), 0.0) / p.trials;
  double ss = 0.0;
  for (double c : counts) ss += (c - mean) * (c - mean);
  p.mean = mean;
  p.sd = p.trials > 1 ? std::sqrt(ss / (p.trials - 1)) : 0.0;
  return p;
}

Parking compute_parking(const Packing& packing, const Contacts& contacts, int trials,
                        std::uint64_t seed) {
  Parking out;
  out.large = large_species(packing);
  out.small = small_species(packing);
  double sum_l = 0.0, n_l = 0.0, sum_s = 0.0, n_s = 0.0;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    if (packing.species[i] == out.large) sum_l += packing.r[i], n_l += 1.0;
    if (packing.species[i] == out.small) sum_s += packing.r[i], n_s += 1.0;
  }
  if (n_l == 0.0 || n_s == 0.0) return out;
  out.size_ratio = (sum_l / n_l) / (sum_s / n_s);
  out.parking = random_parking_number(out.size_ratio, trials, seed);
  out.upper_bound = parking_upper_bound(out.size_ratio);

  // Per large particle: small neighbors with centres at distances in [ρ_min, ρ_max] and
  // radii ≥ r_min, pairwise ≥ 2 r_min apart (no overlap), have angular separations θ with
  // 2 ρ_max² (1 − cos θ) ≥ 4 r_min² − (ρ_max − ρ_min)², which bounds their number.
  struct Shell {
    std::size_t count = 0;
    double rho_min = std::numeric_limits<double>::infinity();
    double rho_max = 0.0;
    double r_min = std::numeric_limits<double>::infinity();
  };
  std::vector<Shell> shell(packing.size());
  auto add = [&](std::size_t big, std::size_t small, double dist) {
    Shell& s = shell[big];
    ++s.count;
    s.rho_min = std::min(s.rho_min, dist);
    s.rho_max = std::max(s.rho_max, dist);
    s.r_min = std::min(s.r_min, packing.r[small]);
  };
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const std::size_t a = contacts.i[k];
    const std::size_t b = contacts.j[k];
    if (packing.species[a] == out.large && packing.species[b] == out.small)
      add(a, b, contacts.distance[k]);
    if (packing.species[b] == out.large && packing.species[a] == out.small)
      add(b, a, contacts.distance[k]);
  }
  for (std::size_t i = 0; i < packing.size(); ++i) {
    if (packing.species[i] != out.large) continue;
    ++out.checked;
    const Shell& s = shell[i];
    out.max_count = std::max(out.max_count, s.count);
    if (s.count < 3) continue;
    const double spread = s.rho_max - s.rho_min;
    const double room = 4.0 * s.r_min * s.r_min - spread * spread;
    if (room <= 0.0) continue;
    const double cos_theta = 1.0 - room / (2.0 * s.rho_max * s.rho_max);
    const int bound = fejes_toth_bound(std::acos(std::clamp(cos_theta, -1.0, 1.0)));
    if (s.count > static_cast<std::size_t>(bound)) ++out.violations;
  }
  return out;
}

}  // namespace beadpack
