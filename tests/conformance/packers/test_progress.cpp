// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// Every packer reports its progress (issue 16, defect 4: "long runs show progress with an
// ETA"): the states a run sends are consistent (done within total, never going back within a
// phase) and carry an estimate of the wall time left, finite and not negative.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "core/Progress.hpp"
#include "packers/Packer.hpp"
#include "scene/SceneFile.hpp"

using namespace beadpack;

namespace {

class Recorder final : public Progress {
 public:
  void update(const ProgressState& state) override { states.push_back(state); }
  std::vector<ProgressState> states;
};

// Runs of one to a few seconds: long enough for the packers' progress ticks.
Scene scene_for(Method m) {
  const std::string quick = std::string(BEADPACK_SOURCE_DIR) + "/experiments/scenes/quick.toml";
  if (m == Method::Deposition)
    return load_scene(
        quick, {"container.diameter=0.08", "container.height=0.2", "composition.count=20000"});
  if (m == Method::Dem)
    return load_scene(quick, {"composition.count=300", "container.diameter=0.01",
                              "dem.dt_factor=0.1", "dem.settle_speed=5e-3"});
  return load_scene(quick, {});
}

}  // namespace

TEST_CASE("every packer reports progress with a time-left estimate", "[packers][progress]") {
  for (const Method m : {Method::Dem, Method::Deposition, Method::Ls}) {
    DYNAMIC_SECTION(method_name(m)) {
      Recorder progress;
      run_method(m, scene_for(m), 3, progress);
      REQUIRE_FALSE(progress.states.empty());
      std::size_t with_eta = 0;
      for (std::size_t i = 0; i < progress.states.size(); ++i) {
        const ProgressState& s = progress.states[i];
        INFO("state " << i << ": " << s.phase << " " << s.done << "/" << s.total << " " << s.unit);
        CHECK_FALSE(s.phase.empty());
        CHECK_FALSE(s.unit.empty());
        CHECK(s.done >= 0.0);
        if (s.total > 0.0) CHECK(s.done <= s.total);
        if (i > 0 && progress.states[i - 1].phase == s.phase)
          CHECK(s.done >= progress.states[i - 1].done);
        if (s.eta_s) {
          ++with_eta;
          CHECK(std::isfinite(*s.eta_s));
          CHECK(*s.eta_s >= 0.0);
        }
      }
      CHECK(with_eta > 0);
    }
  }
}
