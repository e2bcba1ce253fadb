// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "io/Report.hpp"

namespace beadpack {

// Placeholder until src/analysis lands (issue 6): the report holds only what needs no analysis.
nlohmann::json analysis_report(const Packing& packing, const AnalysisSettings& settings,
                               std::uint64_t seed) {
  nlohmann::json report;
  report["particles"] = packing.size();
  report["contact_gap"] = settings.contact_gap();
  report["seed"] = seed;
  report["analysis"] = "not built yet";
  return report;
}

}  // namespace beadpack
