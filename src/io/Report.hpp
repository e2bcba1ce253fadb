// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

#include "core/Packing.hpp"
#include "scene/Scene.hpp"

namespace beadpack {

struct AnalysisResult;

/// report.json of an analysis already run (analysis/Analysis.hpp), with the `seed` it used.
nlohmann::json analysis_report(const AnalysisResult& analysis, std::uint64_t seed);

/// The analysis of one packing as report.json holds it (keys of DESIGN.md "report.json"):
/// runs every compute of src/analysis with `settings`; `seed` drives the random parts
/// (parking-number trials), so one packing and one seed give one report.
/// `keep_shallow_bed`: as analyze_packing's.
nlohmann::json analysis_report(const Packing& packing, const AnalysisSettings& settings,
                               std::uint64_t seed, bool keep_shallow_bed = false);

}  // namespace beadpack
