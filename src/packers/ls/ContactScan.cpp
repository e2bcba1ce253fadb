// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// The ls packer's hot loop (a prediction scans ~15 neighbors): four 64-byte records are
// loaded whole and transposed in registers into the eight fields [x y z t | vx vy vz a], and
// every case of the root and the final reduction over the lanes is a mask, not a branch (the
// sign of b is a coin toss in a fluid). Why and what it paid: experiments/ls-notes.md,
// "Moved from code comments".
//
// Same bits as pair_collision_time: every lane does that function's operations in its
// order, no FMA (fp-contract=off on both entries, and neither target has FMA), square roots
// correctly rounded in both, no reassociation.
#include "packers/ls/ContactScan.hpp"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

#include "core/Cpu.hpp"

namespace beadpack {

namespace {
using V4 = double __attribute__((vector_size(32)));
using M4 = std::int64_t __attribute__((vector_size(32)));

static_assert(sizeof(LsParticle) == 64, "the scan loads a sphere as two 32-byte halves");

// The lower (x, y, z, t) or upper (vx, vy, vz, a) half of a record. memcpy: the vector
// type must not be assumed aligned, and this is how GCC emits a plain unaligned load.
[[gnu::always_inline]] inline V4 load_half(const LsParticle* p, std::size_t half) {
  V4 v;
  std::memcpy(&v, reinterpret_cast<const unsigned char*>(p) + 32 * half, sizeof v);
  return v;
}

// Rows of a, b, c, d become columns: f[k] = (a[k], b[k], c[k], d[k]).
[[gnu::always_inline]] inline void transpose(V4 a, V4 b, V4 c, V4 d, V4* f) {
  const V4 ab_even = __builtin_shuffle(a, b, M4{0, 4, 2, 6});  // a0 b0 a2 b2
  const V4 ab_odd = __builtin_shuffle(a, b, M4{1, 5, 3, 7});   // a1 b1 a3 b3
  const V4 cd_even = __builtin_shuffle(c, d, M4{0, 4, 2, 6});
  const V4 cd_odd = __builtin_shuffle(c, d, M4{1, 5, 3, 7});
  f[0] = __builtin_shuffle(ab_even, cd_even, M4{0, 1, 4, 5});
  f[2] = __builtin_shuffle(ab_even, cd_even, M4{2, 3, 6, 7});
  f[1] = __builtin_shuffle(ab_odd, cd_odd, M4{0, 1, 4, 5});
  f[3] = __builtin_shuffle(ab_odd, cd_odd, M4{2, 3, 6, 7});
}

// The eight fields x y z t vx vy vz a of four records, one vector each.
[[gnu::always_inline]] inline void load_fields(const LsParticle* const* p, V4* f) {
  transpose(load_half(p[0], 0), load_half(p[1], 0), load_half(p[2], 0), load_half(p[3], 0), f);
  transpose(load_half(p[0], 1), load_half(p[1], 1), load_half(p[2], 1), load_half(p[3], 1), f + 4);
}

[[gnu::always_inline]] inline ScanResult scan(const LsParticle* particles, const std::uint32_t* row,
                                              std::uint32_t count, const ScanSubject& subject,
                                              const ScanFrame& frame) {
  constexpr int width = 4;
  const double infinity = std::numeric_limits<double>::infinity();
  const V4 zero{};
  const V4 none = zero + infinity;
  const double now = frame.now;
  const double s_now = frame.scale;
  const double gamma = frame.growth_rate;
  const double lx = frame.length[0], ly = frame.length[1], lz = frame.length[2];
  const double ix = frame.inverse_length[0], iy = frame.inverse_length[1],
               iz = frame.inverse_length[2];

  V4 best = none;
  M4 lane{};
  for (int l = 0; l < width; ++l) lane[l] = l;
  const M4 end = M4{} + static_cast<std::int64_t>(count);
  M4 best_index = end;
  for (std::uint32_t k = 0; k < count; k += width, lane += width) {
    const LsParticle* p[width];
    for (int l = 0; l < width; ++l) p[l] = particles + row[k + static_cast<std::uint32_t>(l)];
    V4 f[8];
    load_fields(p, f);
    const V4 qx = f[0], qy = f[1], qz = f[2], qt = f[3], qu = f[4], qw = f[5], qe = f[6], qa = f[7];

    // The neighbor at the present, relative to the subject, its minimum image: Domain's
    // formula (nearest_image) on four lanes, so the scan and the scalar event loop see the
    // same images bit for bit (a non-periodic axis has inverse length 0: left alone).
    const V4 dt = now - qt;
    const V4 x = nearest_image((qx + qu * dt) - subject.x, lx, ix);
    const V4 y = nearest_image((qy + qw * dt) - subject.y, ly, iy);
    const V4 z = nearest_image((qz + qe * dt) - subject.z, lz, iz);
    const V4 u = qu - subject.u;
    const V4 w = qw - subject.w;
    const V4 e = qe - subject.e;
    const V4 half_sum = 0.5 * (subject.a + qa);

    // pair_collision_time, lane by lane.
    const V4 sigma0 = half_sum * s_now;
    const V4 g = half_sum * gamma;
    const V4 b = (x * u + y * w + z * e) - sigma0 * g;
    const V4 a = (u * u + w * w + e * e) - g * g;
    const V4 c = (x * x + y * y + z * z) - sigma0 * sigma0;
    const V4 disc = b * b - a * c;
    const V4 positive = disc < 0.0 ? zero : disc;  // std::max(disc, 0.0)
    V4 root;
    for (int l = 0; l < width; ++l) root[l] = std::sqrt(positive[l]);
    const M4 closing = b < 0.0;
    const V4 q = closing ? root - b : -(b + root);
    const V4 t = (closing ? c : q) / (closing ? q : a);
    const M4 hit =
        ((closing & ((disc >= 0.0) | (c <= 0.0))) | (~closing & (a < 0.0))) & (lane < end);
    const V4 t0 = t < 0.0 ? zero : t;  // std::max(t, 0.0)
    const V4 when = (~closing & (disc < 0.0)) ? zero : t0;
    const V4 time = hit ? now + when : none;

    const M4 earlier = time < best;
    best = earlier ? time : best;
    best_index = earlier ? lane : best_index;
  }

  // The earliest lane, then the smallest index among the lanes holding it, by swapping
  // pairs and halves (no branch: which lane wins is a coin toss). A lane never holds an
  // index past count unless its time is +∞.
  const auto lane_min = [](auto v) {  // the least of four lanes, in every lane
    const auto pairs = __builtin_shuffle(v, M4{1, 0, 3, 2});
    v = v < pairs ? v : pairs;
    const auto halves = __builtin_shuffle(v, M4{2, 3, 0, 1});
    return v < halves ? v : halves;
  };
  const V4 earliest = lane_min(best);
  const M4 index = lane_min(best == earliest ? best_index : end);
  if (!(earliest[0] < infinity)) return {infinity, count};
  return {earliest[0], static_cast<std::uint32_t>(index[0])};
}

// One entry per instruction set, the same arithmetic. fp-contract=off: no fused multiply-add
// may ever be formed (neither target has FMA; this keeps it so if one is added).
[[gnu::optimize("no-math-errno", "fp-contract=off")]] ScanResult scan_baseline(
    const LsParticle* particles, const std::uint32_t* row, std::uint32_t count,
    const ScanSubject& subject, const ScanFrame& frame) {
  return scan(particles, row, count, subject, frame);
}
#if BEADPACK_X86_SIMD
[[gnu::target("avx2"), gnu::optimize("no-math-errno", "fp-contract=off")]] ScanResult scan_avx2(
    const LsParticle* particles, const std::uint32_t* row, std::uint32_t count,
    const ScanSubject& subject, const ScanFrame& frame) {
  return scan(particles, row, count, subject, frame);
}
#endif
}  // namespace

bool scan_isa_available(ScanIsa isa) {
  switch (isa) {
    case ScanIsa::Baseline:
      return true;
    case ScanIsa::Avx2:
      return cpu_has_avx2();
  }
  return false;
}

ScanIsa best_scan_isa() {
  static const ScanIsa best = scan_isa_available(ScanIsa::Avx2) ? ScanIsa::Avx2 : ScanIsa::Baseline;
  return best;
}

ScanResult earliest_contact(const LsParticle* particles, const std::uint32_t* row,
                            std::uint32_t count, const ScanSubject& subject, const ScanFrame& frame,
                            ScanIsa isa) {
  switch (isa) {
    case ScanIsa::Avx2:
#if BEADPACK_X86_SIMD
      return scan_avx2(particles, row, count, subject, frame);
#else
      break;  // not built: cpu_has_avx2() is false, so no engine asks for it
#endif
    case ScanIsa::Baseline:
      break;
  }
  return scan_baseline(particles, row, count, subject, frame);
}

}  // namespace beadpack
