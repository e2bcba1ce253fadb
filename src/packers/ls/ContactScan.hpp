// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

// The earliest contact of one sphere with the spheres of its neighbor list: the inner loop
// of the Lubachevsky–Stillinger event prediction (Donev, Torquato & Stillinger 2005,
// J. Comput. Phys. 202:737, doi:10.1016/j.jcp.2004.08.014). Each contact time is geometry's
// pair_collision_time (the cancellation-free root, Press et al. §5.6) with the same IEEE
// operations in the same order, so the result is bit-identical to a scalar loop over that
// function — the unit test "the contact scan equals a scalar loop over pair_collision_time"
// holds it to that.

#include <cstdint>

#include "packers/ls/LsState.hpp"

namespace beadpack {

/// The sphere whose contacts are sought, at the present.
struct ScanSubject {
  double x, y, z;  ///< centre now, d̄
  double u, w, e;  ///< velocity, √(kT/m)
  double a;        ///< diameter factor
};

/// The frame of the scan: time, growth and the periodic box.
struct ScanFrame {
  double now;                ///< present time, from the time base
  double scale;              ///< s(now)
  double growth_rate;        ///< γ
  double length[3];          ///< box lengths, d̄
  double inverse_length[3];  ///< 1/L on periodic axes, 0 on the others (no image there)
};

/// The first contact: `time` is absolute (now + τ), `index` the position in the row, or
/// `count` with time +∞ when none lies ahead. Of equal times the first in the row wins.
struct ScanResult {
  double time;
  std::uint32_t index;
};

/// The instruction sets the scan is built for; each gives the same bits.
enum class ScanIsa {
  Baseline,  ///< x86-64 baseline (SSE2): the four lanes as two register pairs
  Avx2,      ///< four lanes in one register
};
/// The widest the CPU has (checked once).
ScanIsa best_scan_isa();
bool scan_isa_available(ScanIsa isa);
/// Lanes per step: rows must be readable to `count` rounded up to a multiple of it.
inline constexpr std::uint32_t scan_width = 4;

/// Scans `row[0..count)` (indices into `particles`, each stored at its own local time).
/// `row` must be readable up to `count` rounded up to a multiple of scan_width, with every
/// entry a valid index (the lanes past `count` are loaded and ignored), and `particles`
/// must be 64-byte records as LsParticle is. Four neighbors at a time: the records are
/// loaded whole and transposed in registers (no scratch arrays). AVX-512 (eight lanes) was
/// tried: GCC 12 turns its vector-extension compares into scalar code, 2× slower.
ScanResult earliest_contact(const LsParticle* particles, const std::uint32_t* row,
                            std::uint32_t count, const ScanSubject& subject, const ScanFrame& frame,
                            ScanIsa isa);

}  // namespace beadpack
