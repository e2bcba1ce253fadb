// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// The dem integrator and its specialised force kernel (see DemSolver.hpp). Leap-frog:
// Allen & Tildesley, Computer Simulation of Liquids (1987) §3.2; DEM force loop after
// Cundall & Strack 1979 (doi:10.1680/geot.1979.29.1.47).
#include "packers/dem/DemSolver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "core/Cpu.hpp"
#include "packers/dem/ContactLaws.hpp"
#include "packers/dem/Lanes.hpp"
#include "packers/dem/Walls.hpp"

namespace beadpack::dem {

namespace {

template <class Normal>
Normal make_normal(const ContactModel& m) {
  if constexpr (std::is_same_v<Normal, HertzNormal>) {
    return HertzNormal{m.hertz};
  } else {
    return LinearNormal{m.linear};
  }
}

template <class Walls>
Walls make_walls(const Container& c) {
  if constexpr (std::is_same_v<Walls, CylinderWalls>) {
    return CylinderWalls{c.radius()};
  } else {
    return BoxWalls{c.size, c.periodic[0], c.periodic[1]};
  }
}

}  // namespace

template <class Normal, bool Tangential, bool Rolling, class Walls, bool Periodic>
struct Kernel {
  using PairOut = DemSolver::PairOut;

  using Candidate = DemSolver::Candidate;

  // Pair forces in two passes per particle: first its list row is compacted, without a
  // branch, to the entries in contact (about half of them), then only those are evaluated.
  // The in-contact test of an entry is close to a coin toss for the branch predictor; taken
  // out of the force loop it costs no mispredicted branch per entry.
  struct PairKernel {
    Normal normal;
    TangentialSpring tangential;
    RollingModelA rolling;
    Domain domain;
    double dt;
    const Vec3* x;
    const Vec3* v;
    const Vec3* w;
    const double* r;
    const std::uint32_t* nb;
    const PairConstants* constants;
    Vec3* shear;
    std::uint8_t* touching;

    // Writes the entries of [begin, end) whose spheres overlap to `buf`, in list order, and
    // returns how many. An entry whose contact has just ended loses its spring.
    BEADPACK_HOT_INLINE std::size_t find_contacts(std::uint32_t i, const Vec3& xi, double ri,
                                                  std::uint32_t begin, std::uint32_t end,
                                                  Candidate* buf) const {
      std::size_t m = 0;
      for (std::uint32_t p = begin; p < end; ++p) {
        const std::uint32_t j = nb[p];
        Vec3 d = x[j] - xi;
        if constexpr (Periodic) d = domain.minimum_image(d);
        const double rsum = ri + r[j];
        const double dist2 = d.squaredNorm();
        const std::uint8_t now = dist2 < rsum * rsum ? 1 : 0;
        if (now != touching[p]) {  // rare: a contact starts or ends
          if constexpr (Tangential) {
            if (!now) shear[p].setZero();
          }
          touching[p] = now;
        }
        buf[m] = Candidate{d, dist2, p, i, j};
        m += now;
      }
      return m;
    }

    // The force of contacts c[0, L::width) on i, n × F_t and the rolling torque on i into
    // *o[l], one contact per lane (lanes::One: 1, Sse2: 2, Avx2: 4). The formula is one for
    // every L, and so are the laws it calls (ContactLaws.hpp): each lane carries out the IEEE
    // operations of the one-lane kernel, in its order (test_determinism compares them bit for
    // bit). Several lanes pay because the per-contact chain of square roots and divisions is
    // long and serial, and independent chains side by side keep the divider busy; branches
    // become selects there, so both sides of the sliding and the rolling cap are computed.
    template <class L>
    BEADPACK_LANE_INLINE void evaluate_lanes(const Candidate* c, PairOut* const* o) const {
      using D = typename L::D;
      using V3 = lanes::Vec3Of<D>;
      const auto constant = [&](double PairConstants::*field) BEADPACK_LANE_LAMBDA {
        return lanes::load<L>([&](int l) BEADPACK_LANE_LAMBDA { return constants[c[l].p].*field; });
      };
      const D ri = lanes::load<L>([&](int l) BEADPACK_LANE_LAMBDA { return r[c[l].i]; });
      const D rj = lanes::load<L>([&](int l) BEADPACK_LANE_LAMBDA { return r[c[l].j]; });
      const D rsum = ri + rj;
      const D dist =
          lanes::sqrt_of(lanes::load<L>([&](int l) BEADPACK_LANE_LAMBDA { return c[l].dist2; }));
      const V3 nrm =
          lanes::load3<L>([&](int l) BEADPACK_LANE_LAMBDA -> const Vec3& { return c[l].d; }) *
          D(1.0 / dist);
      const V3 wi =
          lanes::load3<L>([&](int l) BEADPACK_LANE_LAMBDA -> const Vec3& { return w[c[l].i]; });
      const V3 wj =
          lanes::load3<L>([&](int l) BEADPACK_LANE_LAMBDA -> const Vec3& { return w[c[l].j]; });
      const V3 vi =
          lanes::load3<L>([&](int l) BEADPACK_LANE_LAMBDA -> const Vec3& { return v[c[l].i]; });
      const V3 vj =
          lanes::load3<L>([&](int l) BEADPACK_LANE_LAMBDA -> const Vec3& { return v[c[l].j]; });
      const V3 v_rel = V3(vi - vj) + V3(wi * ri + wj * rj).cross(nrm);
      const D rate = v_rel.dot(nrm);
      // Each constant is gathered where a law first needs it: gathered all at once, the
      // rolling ones would stay live across the tangential law (more spills in the lanes).
      PairConstantsOf<D> k{};
      k.stiffness = constant(&PairConstants::stiffness);
      k.damping = constant(&PairConstants::damping);
      const NormalResultOf<D> nr = normal.evaluate(k, rsum - dist, rate);
      V3 f = nrm * D(-nr.force);
      if constexpr (Tangential) {
        const V3 v_t = v_rel - nrm * rate;
        V3 sh = lanes::load3<L>([&](int l)
                                    BEADPACK_LANE_LAMBDA -> const Vec3& { return shear[c[l].p]; });
        const V3 ft = tangential.evaluate(sh, nrm, v_t, nr, dt);
        lanes::store3<L>(sh, [&](int l) BEADPACK_LANE_LAMBDA -> Vec3& { return shear[c[l].p]; });
        f = f + ft;
        lanes::store3<L>(nrm.cross(ft),
                         [&](int l) BEADPACK_LANE_LAMBDA -> Vec3& { return o[l]->cross; });
      }
      if constexpr (Rolling) {
        k.r_eff = constant(&PairConstants::r_eff);
        k.spin_step = constant(&PairConstants::spin_step);
        k.inv_spin_step = constant(&PairConstants::inv_spin_step);
        lanes::store3<L>(
            rolling.evaluate_stepped(nrm, wi - wj, k.r_eff, nr.force, k.spin_step, k.inv_spin_step),
            [&](int l) BEADPACK_LANE_LAMBDA -> Vec3& { return o[l]->roll; });
      }
      lanes::store3<L>(f, [&](int l) BEADPACK_LANE_LAMBDA -> Vec3& { return o[l]->force; });
    }

    // Contacts c[0, m) into slot(k): L::width at a time, the rest two at a time and one
    // (`lanes` = 1: all one at a time).
    template <class L, class Slot>
    BEADPACK_LANE_INLINE void evaluate_all(const Candidate* c, std::size_t m, int lanes,
                                           Slot&& slot) const {
      std::size_t k = 0;
      if (lanes > 1) {
        if constexpr (L::width > 2) {
          for (; k + L::width <= m; k += L::width) {
            PairOut* o[L::width];
            for (int l = 0; l < L::width; ++l) o[l] = &slot(k + static_cast<std::size_t>(l));
            evaluate_lanes<L>(c + k, o);
          }
        }
        for (; k + 2 <= m; k += 2) {
          PairOut* o[2] = {&slot(k), &slot(k + 1)};
          evaluate_lanes<lanes::Sse2>(c + k, o);
        }
      }
      for (; k < m; ++k) {
        PairOut* o[1] = {&slot(k)};
        evaluate_lanes<lanes::One>(c + k, o);
      }
    }
  };

  // One batch's contacts c[0, m) into out[k] (`by_entry` false) or out[c[k].p] (true), on
  // lanes of L. Called once per batch through a pointer chosen at the start of a step: the
  // AVX2 version where the CPU has it.
  template <class L>
  BEADPACK_LANE_INLINE static void evaluate_batch(const PairKernel& pair, const Candidate* c,
                                                  std::size_t m, int lanes, PairOut* out,
                                                  bool by_entry) {
    if (by_entry) {
      pair.template evaluate_all<L>(c, m, lanes,
                                    [&](std::size_t k) -> PairOut& { return out[c[k].p]; });
    } else {
      pair.template evaluate_all<L>(c, m, lanes, [&](std::size_t k) -> PairOut& { return out[k]; });
    }
  }
  static void batch_sse2(const PairKernel& pair, const Candidate* c, std::size_t m, int lanes,
                         PairOut* out, bool by_entry) {
    evaluate_batch<lanes::Sse2>(pair, c, m, lanes, out, by_entry);
  }
  // No "fma": contracting a·b + c would change the bits against the other kernels.
  [[gnu::target("avx2")]] static void batch_avx2(const PairKernel& pair, const Candidate* c,
                                                 std::size_t m, int lanes, PairOut* out,
                                                 bool by_entry) {
    evaluate_batch<lanes::Avx2>(pair, c, m, lanes, out, by_entry);
  }
  using BatchFn = void (*)(const PairKernel&, const Candidate*, std::size_t, int, PairOut*, bool);

  // Particles per batch: the contacts of a batch's rows are paired across rows, so that few
  // are left for the one-lane kernel (a row alone has ~2.4 contacts in a settled bed).
  static constexpr std::size_t batch = 32;

  static void advance(DemSolver& s, std::int64_t steps) {
    const ContactModel& model = s.m_config.model;
    const Normal normal = make_normal<Normal>(model);
    const TangentialSpring tangential_wall{{model.wall_friction}};
    const RollingModelA rolling{{model.rolling_friction}};
    const Walls walls = make_walls<Walls>(s.m_config.container);
    const double dt = s.m_config.dt;
    const Vec3 gravity = s.m_config.gravity;
    const double half_skin = 0.5 * s.m_config.skin;
    const double rebuild_disp2 = half_skin * half_skin;
    const std::ptrdiff_t parallel_threshold = s.m_config.parallel_min_particles;
    Particles& P = s.m_state.particles;
    ContactHistory& H = s.m_state.history;
    constexpr int slots = Walls::count;

    for (std::int64_t step = 0; step < steps; ++step) {
      if (s.m_needs_rebuild || s.m_rebuild_every_step) {
        s.rebuild();
        ++s.m_figures.rebuilds;
      }
      const auto n = static_cast<std::ptrdiff_t>(P.size());
      const std::uint32_t* off = H.list.offsets.data();
      const std::uint32_t* nb = H.list.neighbors.data();
      const PairKernel pair{normal,
                            TangentialSpring{{model.friction}},
                            rolling,
                            s.m_domain,
                            dt,
                            P.x.data(),
                            P.v.data(),
                            P.w.data(),
                            P.r.data(),
                            nb,
                            s.m_pair_constants.data(),
                            H.pair_shear.data(),
                            s.m_pair_touching.data()};
      const std::size_t room = s.m_longest_row * batch;
      const auto threads = static_cast<std::size_t>(omp_get_max_threads());
      if (s.m_candidates.size() < room * threads) s.m_candidates.resize(room * threads);
      if (s.m_batch_out.size() < room) s.m_batch_out.resize(room);
      Candidate* candidates = s.m_candidates.data();
      PairOut* batch_out = s.m_batch_out.data();
      // One thread: each pair force goes straight into both particles' sums (Newton's third
      // law, no scratch per entry). Several: each pair force goes into its list slot, and each
      // particle gathers its slots. Both add a particle's terms in one order — the entries
      // where it is second (by first particle), then its own entries — so the two give the
      // same bits.
      const bool threaded = n >= parallel_threshold && omp_get_max_threads() > 1;
      const int lanes = s.m_config.pair_lanes;
      const BatchFn evaluate_batch_fn = lanes == 4 && cpu_has_avx2() ? &batch_avx2 : &batch_sse2;
      Vec3* f_sum = s.m_force_sum.data();
      Vec3* c_sum = s.m_cross_sum.data();
      Vec3* t_sum = s.m_torque_sum.data();
      const double* r = P.r.data();
      const Vec3* x = P.x.data();

      const auto count = static_cast<std::uint32_t>(n);
      if (!threaded) {
        for (std::uint32_t b0 = 0; b0 < count; b0 += batch) {
          const std::uint32_t b1 = std::min<std::uint32_t>(count, b0 + batch);
          std::size_t m = 0;
          for (std::uint32_t i = b0; i < b1; ++i) {
            m += pair.find_contacts(i, x[i], r[i], off[i], off[i + 1], candidates + m);
          }
          evaluate_batch_fn(pair, candidates, m, lanes, batch_out, false);
          // In contact order: a particle's sum gets its terms as the particles before it
          // meet it, then its own (the order the threaded gather uses).
          for (std::size_t k = 0; k < m; ++k) {
            const std::uint32_t i = candidates[k].i;
            const std::uint32_t j = candidates[k].j;
            const PairOut& o = batch_out[k];
            f_sum[i] += o.force;
            f_sum[j] -= o.force;
            if constexpr (Tangential) {
              c_sum[i] += o.cross;
              c_sum[j] += o.cross;
            }
            if constexpr (Rolling) {
              t_sum[i] += o.roll;
              t_sum[j] -= o.roll;
            }
          }
        }
      } else {
        PairOut* out = s.m_pair_out.data();
        const auto batches = static_cast<std::ptrdiff_t>((count + batch - 1) / batch);
#pragma omp parallel
        {
          Candidate* buf = candidates + room * static_cast<std::size_t>(omp_get_thread_num());
#pragma omp for schedule(static)
          for (std::ptrdiff_t b = 0; b < batches; ++b) {
            const auto b0 = static_cast<std::uint32_t>(b * static_cast<std::ptrdiff_t>(batch));
            const std::uint32_t b1 = std::min<std::uint32_t>(count, b0 + batch);
            std::size_t m = 0;
            for (std::uint32_t i = b0; i < b1; ++i) {
              m += pair.find_contacts(i, x[i], r[i], off[i], off[i + 1], buf + m);
            }
            evaluate_batch_fn(pair, buf, m, lanes, out, true);
          }
        }
        const std::uint32_t* roff = s.m_rev_offsets.data();
        const std::uint32_t* rent = s.m_rev_entries.data();
        const std::uint8_t* touching = s.m_pair_touching.data();
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
          const auto i = static_cast<std::size_t>(ii);
          Vec3 f = Vec3::Zero();
          Vec3 c = Vec3::Zero();
          Vec3 t = Vec3::Zero();
          for (std::uint32_t k = roff[i]; k < roff[i + 1]; ++k) {
            const std::uint32_t p = rent[k];
            if (!touching[p]) continue;
            const PairOut& o = out[p];
            f -= o.force;
            if constexpr (Tangential) c += o.cross;
            if constexpr (Rolling) t -= o.roll;
          }
          for (std::uint32_t p = off[i]; p < off[i + 1]; ++p) {
            if (!touching[p]) continue;
            const PairOut& o = out[p];
            f += o.force;
            if constexpr (Tangential) c += o.cross;
            if constexpr (Rolling) t += o.roll;
          }
          f_sum[i] = f;
          c_sum[i] = c;
          t_sum[i] = t;
        }
      }

      // Each particle adds its wall contacts and gravity to its pair sums and takes the
      // leap-frog step; its sums are left at zero for the next step.
      Vec3* xw = P.x.data();
      Vec3* vw = P.v.data();
      Vec3* ww = P.w.data();
      const double* inv_m = P.inv_mass.data();
      const double* inv_i = P.inv_inertia.data();
      Vec3* wall_shear = H.wall_shear.data();
      const Vec3* x0 = H.x_at_build.data();
      double vmax2 = 0.0;
      double disp2 = 0.0;
      // The body is one inlined function called from a plain and from an OpenMP loop: inside
      // an outlined OpenMP region GCC stops inlining Eigen's small expressions.
      const auto update = [&](std::size_t i, double& vmax2_acc,
                              double& disp2_acc) BEADPACK_HOT_LAMBDA {
        Vec3 f = f_sum[i];
        Vec3 cross_sum = c_sum[i];
        Vec3 torque = t_sum[i];
        f_sum[i].setZero();
        c_sum[i].setZero();
        t_sum[i].setZero();
        const double ri = r[i];
        const Vec3 xi = xw[i];
        const Vec3 vi = vw[i];
        const Vec3 wi = ww[i];
        unsigned touched = 0;
        walls.for_each_contact(
            xi, ri, [&](int slot, const Vec3& nrm, double overlap) BEADPACK_HOT_LAMBDA {
              touched |= 1u << slot;
              const Vec3 v_c = vi + (ri * wi).cross(nrm);
              const double rate = v_c.dot(nrm);
              const NormalResult nr = normal.evaluate({overlap, rate, 1.0 / inv_m[i], ri});
              f -= nr.force * nrm;
              if constexpr (Tangential) {
                const Vec3 v_t = v_c - rate * nrm;
                Vec3& sh = wall_shear[i * slots + static_cast<std::size_t>(slot)];
                const Vec3 ft = tangential_wall.evaluate(sh, nrm, v_t, nr, dt);
                f += ft;
                cross_sum += nrm.cross(ft);
              }
              if constexpr (Rolling)
                torque += rolling.evaluate(nrm, wi, ri, nr.force, inv_i[i], dt);
            });
        if constexpr (Tangential) {
          // A wall spring whose contact has ended is gone. Most beads touch no wall and their
          // springs are zero already: writing only the loaded ones keeps those lines clean
          // (the array is 1.9 MB for 40,000 beads, written back every step otherwise).
          for (int slot = 0; slot < slots; ++slot) {
            Vec3& sh = wall_shear[i * slots + static_cast<std::size_t>(slot)];
            if (!((touched >> slot) & 1u) && (sh.x() != 0.0 || sh.y() != 0.0 || sh.z() != 0.0))
              sh.setZero();
          }
        } else {
          (void)touched;
        }
        const Vec3 v_new = vi + (f * inv_m[i] + gravity) * dt;
        const Vec3 x_new = xi + v_new * dt;
        vw[i] = v_new;
        xw[i] = x_new;
        if constexpr (Tangential || Rolling) {
          ww[i] = wi + (ri * cross_sum + torque) * (inv_i[i] * dt);
        }
        vmax2_acc = std::max(vmax2_acc, v_new.squaredNorm());
        disp2_acc = std::max(disp2_acc, (x_new - x0[i]).squaredNorm());
      };
      if (threaded) {
#pragma omp parallel for schedule(static) reduction(max : vmax2, disp2)
        for (std::ptrdiff_t ii = 0; ii < n; ++ii)
          update(static_cast<std::size_t>(ii), vmax2, disp2);
      } else {
        for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) update(i, vmax2, disp2);
      }
      s.m_state.clock.time += dt;
      ++s.m_state.clock.steps;
      s.m_figures.max_speed = std::max(s.m_figures.max_speed, std::sqrt(vmax2));
      if (disp2 > rebuild_disp2) s.m_needs_rebuild = true;
    }
  }
};

namespace {

using AdvanceFn = void (*)(DemSolver&, std::int64_t);

template <class N, bool T, bool R>
AdvanceFn pick_walls(const Container& c) {
  if (c.is_cylinder()) return &Kernel<N, T, R, CylinderWalls, false>::advance;
  if (c.periodic[0] || c.periodic[1]) return &Kernel<N, T, R, BoxWalls, true>::advance;
  return &Kernel<N, T, R, BoxWalls, false>::advance;
}

template <class N, bool T>
AdvanceFn pick_rolling(const ContactModel& m, const Container& c) {
  return m.rolling() ? pick_walls<N, T, true>(c) : pick_walls<N, T, false>(c);
}

template <class N>
AdvanceFn pick_tangential(const ContactModel& m, const Container& c) {
  return m.tangential() ? pick_rolling<N, true>(m, c) : pick_rolling<N, false>(m, c);
}

// The one dispatch point: the kernel for this run's physics, chosen once.
AdvanceFn pick_kernel(const ContactModel& m, const Container& c) {
  return m.normal == Material::NormalModel::Hertz ? pick_tangential<HertzNormal>(m, c)
                                                  : pick_tangential<LinearNormal>(m, c);
}

}  // namespace

DemSolver::DemSolver(const SolverConfig& config)
    : m_config(config),
      m_builder(Domain::of(config.container), config.r_min, config.r_max, config.skin),
      m_domain(Domain::of(config.container)) {
  if (!(config.dt > 0.0) || !(config.skin > 0.0)) {
    throw std::invalid_argument("DemSolver: dt and skin must be > 0");
  }
  m_periodic = m_domain.periodic[0] || m_domain.periodic[1] || m_domain.periodic[2];
  m_state.history.wall_slots =
      config.container.is_cylinder() ? CylinderWalls::count : BoxWalls::count;
  m_advance = pick_kernel(config.model, config.container);
}

void DemSolver::reserve(std::size_t n) {
  Particles& p = m_state.particles;
  p.x.reserve(n);
  p.v.reserve(n);
  p.w.reserve(n);
  p.r.reserve(n);
  p.inv_mass.reserve(n);
  p.inv_inertia.reserve(n);
  p.species.reserve(n);
  m_state.history.x_at_build.reserve(n);
  m_state.history.wall_shear.reserve(n * static_cast<std::size_t>(m_state.history.wall_slots));
  m_rev_offsets.reserve(n + 1);
}

void DemSolver::add(const Vec3& x, const Vec3& v, double r, double density, std::uint16_t species,
                    const Vec3& w) {
  if (r < m_config.r_min * (1.0 - 1e-12) || r > m_config.r_max * (1.0 + 1e-12)) {
    throw std::invalid_argument("DemSolver::add: radius outside [r_min, r_max]");
  }
  Particles& p = m_state.particles;
  const double mass = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  p.x.push_back(x);
  p.v.push_back(v);
  p.w.push_back(w);
  p.r.push_back(r);
  p.inv_mass.push_back(1.0 / mass);
  p.inv_inertia.push_back(1.0 / (0.4 * mass * r * r));
  p.species.push_back(species);
  m_needs_rebuild = true;
}

void DemSolver::advance(std::int64_t steps) { m_advance(*this, steps); }

StepFigures DemSolver::take_step_figures() { return std::exchange(m_figures, StepFigures{}); }

void DemSolver::rebuild() {
  Particles& P = m_state.particles;
  ContactHistory& H = m_state.history;
  const std::size_t n = P.size();
  if (m_periodic) {
    for (auto& x : P.x) x = m_domain.wrap(x);
  }
  std::swap(H.list, m_old_list);
  std::swap(H.pair_shear, m_old_shear);
  m_builder.build(P.x, P.r, NeighborList::Kind::Half, H.list);

  // Hand the springs over: both rows are sorted by j, so one merge per particle.
  const std::size_t entries = H.list.entry_count();
  H.pair_shear.resize(entries);
  const std::size_t old_n = m_old_list.sphere_count();
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t q = i < old_n ? m_old_list.offsets[i] : 0;
    const std::uint32_t q_end = i < old_n ? m_old_list.offsets[i + 1] : 0;
    for (std::uint32_t p = H.list.offsets[i]; p < H.list.offsets[i + 1]; ++p) {
      const std::uint32_t j = H.list.neighbors[p];
      while (q < q_end && m_old_list.neighbors[q] < j) ++q;
      H.pair_shear[p] = (q < q_end && m_old_list.neighbors[q] == j) ? m_old_shear[q] : Vec3::Zero();
    }
  }
  H.wall_shear.resize(n * static_cast<std::size_t>(H.wall_slots), Vec3::Zero());

  // Reverse index: for each particle, the entries where it is the second of the pair, in
  // increasing entry order (a counting sort).
  m_rev_offsets.assign(n + 1, 0);
  for (std::size_t p = 0; p < entries; ++p) ++m_rev_offsets[H.list.neighbors[p] + 1];
  for (std::size_t i = 0; i < n; ++i) m_rev_offsets[i + 1] += m_rev_offsets[i];
  m_rev_entries.resize(entries);
  {
    // The old list has handed its springs over: its offsets serve as the cursor (no
    // allocation once grown).
    std::vector<std::uint32_t>& cursor = m_old_list.offsets;
    cursor.assign(m_rev_offsets.begin(), m_rev_offsets.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t p = H.list.offsets[i]; p < H.list.offsets[i + 1]; ++p) {
        m_rev_entries[cursor[H.list.neighbors[p]]++] = p;
      }
    }
    // Leave the old list well formed (empty rows) for the next hand-over's bounds.
    m_old_list.offsets.assign(1, 0);
    m_old_list.neighbors.clear();
  }
  // Slots start at zero. Every entry starts as "touching", so that the first step that finds
  // it apart clears its handed-over spring (a flag of 0 would leave a stale spring behind).
  m_pair_out.resize(entries);
  m_pair_constants.resize(entries);
  m_longest_row = 0;
  for (std::size_t i = 0; i < n; ++i) {
    m_longest_row = std::max<std::size_t>(m_longest_row, H.list.offsets[i + 1] - H.list.offsets[i]);
  }
  {
    const ContactModel& model = m_config.model;
    const HertzNormal hertz{model.hertz};
    const LinearNormal linear{model.linear};
    const bool is_hertz = model.normal == Material::NormalModel::Hertz;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t p = H.list.offsets[i]; p < H.list.offsets[i + 1]; ++p) {
        const std::uint32_t j = H.list.neighbors[p];
        const double r_eff = P.r[i] * P.r[j] / (P.r[i] + P.r[j]);
        const double m_eff = 1.0 / (P.inv_mass[i] + P.inv_mass[j]);
        PairConstants c = is_hertz ? hertz.constants(r_eff, m_eff) : linear.constants(r_eff, m_eff);
        c.spin_step = m_config.dt * (P.inv_inertia[i] + P.inv_inertia[j]);
        c.inv_spin_step = 1.0 / c.spin_step;
        m_pair_constants[p] = c;
      }
    }
  }
  m_pair_touching.assign(entries, 1);
  m_force_sum.resize(n, Vec3::Zero());
  m_cross_sum.resize(n, Vec3::Zero());
  m_torque_sum.resize(n, Vec3::Zero());
  H.x_at_build = P.x;
  m_needs_rebuild = false;
}

double DemSolver::kinetic_energy() const {
  const Particles& p = m_state.particles;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e += 0.5 * p.v[i].squaredNorm() / p.inv_mass[i] + 0.5 * p.w[i].squaredNorm() / p.inv_inertia[i];
  }
  return e;
}

std::pair<double, double> DemSolver::overlap_figures() const {
  const Particles& P = m_state.particles;
  const NeighborList& list = m_state.history.list;
  double worst = 0.0;
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i + 1 < list.offsets.size() && i < P.size(); ++i) {
    for (const std::uint32_t j : list.of(i)) {
      const double dist = m_domain.minimum_image(P.x[j] - P.x[i]).norm();
      const double depth = P.r[i] + P.r[j] - dist;
      if (depth <= 0.0) continue;
      const double rel = depth / (2.0 * std::min(P.r[i], P.r[j]));
      worst = std::max(worst, rel);
      sum += rel;
      ++count;
    }
  }
  return {worst, count ? sum / static_cast<double>(count) : 0.0};
}

std::size_t DemSolver::contact_count() const {
  const Particles& P = m_state.particles;
  const NeighborList& list = m_state.history.list;
  std::size_t count = 0;
  for (std::size_t i = 0; i + 1 < list.offsets.size() && i < P.size(); ++i) {
    for (const std::uint32_t j : list.of(i)) {
      if (m_domain.minimum_image(P.x[j] - P.x[i]).norm() < P.r[i] + P.r[j]) ++count;
    }
  }
  return count;
}

}  // namespace beadpack::dem
