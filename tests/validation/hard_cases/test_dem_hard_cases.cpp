// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// dem at the edges of its input (issue 16, "Hard cases"): each case packs soundly or is
// refused with the named error (InputError: exit 2 on the command line). [slow][hard]: out of
// the fast loop (`ctest -LE slow`).
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <variant>

#include "HardCases.hpp"
#include "core/Errors.hpp"
#include "packers/dem/DemModel.hpp"
#include "packers/dem/DemSolver.hpp"

using namespace beadpack;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

double stable_factor(const Scene& scene) {
  return dem::stable_dt_factor(dem::make_contact_model(*scene.material, scene.species));
}

}  // namespace

TEST_CASE("dem hard case: one bead comes to rest on the floor", "[dem][slow][hard]") {
  test::MonoScene m;
  m.count = 1;
  const Scene scene = m.scene();
  const RunResult result = test::run_quietly(Method::Dem, scene);
  test::require_sound(result, scene, test::soft_overlap_rel);
  // At rest on the floor: its centre one radius up, less the Hertz overlap under its own
  // weight (≈ 0.01 % of d at E = 1e7 Pa), well inside soft_overlap_rel.
  CHECK_THAT(result.packing.x[0].z(), WithinAbs(0.5 * m.d, test::soft_overlap_rel * m.d));
}

TEST_CASE("dem hard case: a vessel three beads wide", "[dem][slow][hard]") {
  test::MonoScene m;
  m.vessel_diameter = 3 * m.d;
  m.count = 30;
  const Scene scene = m.scene();
  test::require_sound(test::run_quietly(Method::Dem, scene), scene, test::soft_overlap_rel);
}

TEST_CASE("dem hard case: friction 0 and 1", "[dem][slow][hard]") {
  for (const double mu : {0.0, 1.0}) {
    DYNAMIC_SECTION("friction " << mu) {
      test::MonoScene m;
      m.friction = mu;
      m.count = 40;
      const Scene scene = m.scene();
      test::require_sound(test::run_quietly(Method::Dem, scene), scene, test::soft_overlap_rel);
    }
  }
}

TEST_CASE("dem hard case: restitution 0.01 and 1.0", "[dem][slow][hard]") {
  for (const double e : {0.01, 1.0}) {
    DYNAMIC_SECTION("restitution " << e) {
      test::MonoScene m;
      m.restitution = e;
      m.count = 40;
      Scene scene = m.scene();
      // Heavy damping lowers the stable limit: stay at half of it (the default 0.02 may be
      // above it; that refusal is the dt_factor case's subject).
      scene.dem.dt_factor = std::min(scene.dem.dt_factor, 0.5 * stable_factor(scene));
      test::require_sound(test::run_quietly(Method::Dem, scene), scene, test::soft_overlap_rel);
    }
  }
}

TEST_CASE("dem hard case: dt_factor at 0.9 of the stable limit runs, at 1.1 is refused",
          "[dem][slow][hard]") {
  test::MonoScene m;
  m.count = 30;
  Scene scene = m.scene();
  const double limit = stable_factor(scene);
  scene.dem.dt_factor = 0.9 * limit;
  test::require_sound(test::run_quietly(Method::Dem, scene), scene, test::soft_overlap_rel);
  scene.dem.dt_factor = 1.1 * limit;
  REQUIRE_THROWS_AS(test::run_quietly(Method::Dem, scene), InputError);
  REQUIRE_THROWS_WITH(test::run_quietly(Method::Dem, scene), Contains("dem.dt_factor") &&
                                                                 Contains("stable limit") &&
                                                                 Contains(format_value(limit)));
}

TEST_CASE("dem hard case: size ratio 10", "[dem][slow][hard]") {
  // 2 mm and 0.2 mm beads, S 1 % of the solid: N_S / N_L = (0.01 / 0.99) · 10³ = 10.1, so of
  // 110 beads 9.9 are L: 10 L and 100 S (largest remainder). The time step is set by the small
  // bead's contact (ten times shorter than the large one's), the small beads rattle in the large
  // ones' gaps, and the cell grid holds both sizes. S beads struck by L ones are thrown well above
  // the vessel and fall back. The settle rule weighs speeds by mass (kinetic_energy): a 0.2 mm bead
  // rattling in a cage of large ones moves the bed by nothing, and the largest speed would wait for
  // every one. dt at half the stable limit (at most 0.1 of the contact), five times the default:
  // the small bead's short contact makes this the slowest hard case.
  Scene scene = test::binary_scene(10.0, 0.01, 110);
  scene.dem.settle_rule = DemSettings::SettleRule::KineticEnergy;
  scene.dem.dt_factor = std::min(0.1, 0.5 * stable_factor(scene));
  const RunResult result = test::run_quietly(Method::Dem, scene);
  test::require_sound(result, scene, test::soft_overlap_rel);
  std::size_t small = 0;
  for (const std::uint16_t s : result.packing.species) small += s == 1 ? 1 : 0;
  CHECK(small == 100);
}

TEST_CASE("dem hard case: a very stiff material with the automatic time step",
          "[dem][slow][hard]") {
  // E = 1e11 Pa (a metal) instead of 1e7: the Hertz contact lasts t_c ∝ E^(-2/5), 40 times
  // shorter, and the automatic step follows it, so the run is slow but correct: the overlap
  // at rest shrinks as E^(-2/3) (Hertz: δ ∝ (F / E*)^(2/3)), here to ~0.01 % of the
  // soft-material bound. A bed of thousands at this stiffness is refused before its first
  // step by the work estimate, naming dem.max_time (tests/unit/app/test_work_estimate_cli).
  test::MonoScene m;
  m.count = 3;
  std::string text = m.text();
  const std::string soft_line = "youngs_modulus = 1.0e7\n";
  text.replace(text.find(soft_line), soft_line.size(), "youngs_modulus = 1.0e11\n");
  const Scene scene = parse_scene(text, "hard.toml");
  REQUIRE(scene.material->youngs_modulus == 1.0e11);
  const RunResult result = test::run_quietly(Method::Dem, scene);
  // The soft bound scaled by (1e7 / 1e11)^(2/3) ≈ 2e-3, with the same six-fold margin.
  test::require_sound(result, scene, test::soft_overlap_rel * std::pow(1e-4, 2.0 / 3.0));
  const auto dt_of = [](const Scene& s) {
    return dem::derive_time_step(s, dem::make_contact_model(*s.material, s.species)).dt;
  };
  const auto* dt = result.info.find("dt");
  REQUIRE(dt != nullptr);
  CHECK(std::get<double>(*dt) == dt_of(scene));
  // t_c ∝ E*^(-2/5) at the same impact speed (Hertz 1882; Johnson 1985, Contact Mechanics, on
  // impact): 1e4^(2/5).
  CHECK_THAT(dt_of(m.scene()) / dt_of(scene),
             Catch::Matchers::WithinRel(std::pow(1e4, 0.4), tol::round_off));
}

TEST_CASE("dem hard case: beads inserted touching each other, the floor and the wall",
          "[dem][slow][hard]") {
  // Beads that start at exact contact (zero gap: the contact law's first evaluation is at
  // δ = 0, and the tangential spring starts from nothing): a column of three on the floor, a
  // pair touching each other and the cylinder wall, and a touching pair poured at the insert
  // speed. Radius 2⁻¹⁰ m, so every contact distance is exact. They must come to rest with
  // soft-sphere overlaps, the column in its order, one diameter per bead.
  test::MonoScene m;
  const double r = 1.0 / 1024.0;
  m.d = 2.0 * r;
  const Scene scene = m.scene();
  const dem::ContactModel model = dem::make_contact_model(*scene.material, scene.species);
  dem::SolverConfig config;
  config.model = model;
  config.container = scene.container;
  config.gravity = Vec3(0.0, 0.0, -scene.dem.gravity);
  config.dt = dem::derive_time_step(scene, model).dt;
  config.skin = scene.dem.skin * m.d;
  config.r_min = r;
  config.r_max = r;
  dem::DemSolver solver(config);
  const double density = scene.species[0].density;
  const double R = scene.container.radius();
  for (int k = 0; k < 3; ++k) solver.add(Vec3(0, 0, (2 * k + 1) * r), Vec3::Zero(), r, density, 0);
  solver.add(Vec3(R - r, 0, r), Vec3::Zero(), r, density, 0);      // on the wall and the floor
  solver.add(Vec3(R - 3 * r, 0, r), Vec3::Zero(), r, density, 0);  // touches the one above
  const Vec3 poured(0, 0, -scene.dem.insert_speed);
  solver.add(Vec3(0, R - r, 16 * r), poured, r, density, 0);
  solver.add(Vec3(0, R - r, 18 * r), poured, r, density, 0);
  // 0.3 s: the poured pair falls 14 r ≈ 14 mm in ≈ 0.05 s; the rest is for damping, at
  // restitution 0.5 each bounce keeps a quarter of the energy.
  const auto steps = static_cast<std::int64_t>(std::ceil(0.3 / config.dt));
  solver.advance(steps);
  const dem::Particles& p = solver.state().particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    INFO("bead " << i);
    REQUIRE(p.x[i].allFinite());
    REQUIRE(p.v[i].allFinite());
    CHECK(p.x[i].z() > 0.0);
    CHECK(std::hypot(p.x[i].x(), p.x[i].y()) < R);
  }
  CHECK(solver.overlap_figures().first <= test::soft_overlap_rel);
  // The column stands: each bead one diameter over the last, less the soft overlaps.
  for (int k = 0; k < 3; ++k) {
    CHECK_THAT(p.x[static_cast<std::size_t>(k)].z(),
               WithinAbs((2 * k + 1) * r, 3 * test::soft_overlap_rel * m.d));
  }
  // At rest: the fall's speed (√(2 g h) ≈ 0.5 m/s) damped below the settle speed.
  for (std::size_t i = 0; i < p.size(); ++i) CHECK(p.v[i].norm() < scene.dem.settle_speed);
}

TEST_CASE("dem hard case: with allow_unstable a run that blows up stops naming the step and bead",
          "[dem][slow][hard]") {
  // dt five times the stable limit, let through by dem.allow_unstable: the first contacts
  // (the floor, ≈ 0.07 s in) gain energy at every step. The run must stop with a RunError
  // that names the step, the bead and the cause, not run on to max_time or return NaNs.
  test::MonoScene m;
  m.count = 20;
  m.dem_extra = "allow_unstable = true\n";
  Scene scene = m.scene();
  scene.dem.dt_factor = 5.0 * stable_factor(scene);
  try {
    (void)test::run_quietly(Method::Dem, scene);
    FAIL("an unstable run packed");
  } catch (const RunError& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK_THAT(message, Contains("at step ") && Contains(" bead ") &&
                            Contains("dem.allow_unstable = true") &&
                            Contains("above the stable limit"));
  }
}

TEST_CASE("dem hard case: zero size spread", "[dem][slow][hard]") {
  // One size is the fixed distribution: every bead the same, a bed that packs soundly. A
  // normal distribution of sd 0 is refused with the table that gives one size.
  test::MonoScene m;
  m.count = 40;
  const Scene scene = m.scene();
  const RunResult result = test::run_quietly(Method::Dem, scene);
  test::require_sound(result, scene, test::soft_overlap_rel);
  for (const double r : result.packing.r) REQUIRE(r == 0.5 * m.d);
  std::string text = m.text();
  const std::string fixed = "diameter = { distribution = \"fixed\", value = 0.002 }";
  REQUIRE(text.find(fixed) != std::string::npos);
  text.replace(text.find(fixed), fixed.size(),
               "diameter = { distribution = \"normal\", mean = 2e-3, sd = 0.0, min = 1.9e-3, "
               "max = 2.1e-3 }");
  REQUIRE_THROWS_WITH(parse_scene(text, "hard.toml"),
                      Contains("sd") && Contains("distribution = \"fixed\", value = 0.002"));
}
