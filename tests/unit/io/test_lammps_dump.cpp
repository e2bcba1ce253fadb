// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <set>

#include "io/LammpsDump.hpp"
#include "support/Files.hpp"
#include "support/Tolerances.hpp"
#include "unit/io/IoTestSupport.hpp"

using namespace beadpack;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

const char* const kLiggghtsDump =
    "ITEM: TIMESTEP\n"
    "200000\n"
    "ITEM: NUMBER OF ATOMS\n"
    "3\n"
    "ITEM: BOX BOUNDS ff ff ff\n"
    "-1.0000000000e-02 1.0000000000e-02\n"
    "-1.0000000000e-02 1.0000000000e-02\n"
    "0.0000000000e+00 5.0000000000e-02\n"
    "ITEM: ATOMS id type x y z vx vy vz fx fy fz omegax omegay omegaz radius \n"
    "3 1 1.0000000000e-03 -2.0000000000e-03 1.2000000000e-03 0 0 0 0 0 -1.5e-05 0 0 0 "
    "1.2000000000e-03 \n"
    "1 2 -4.0e-03 3.0e-03 1.0e-03 1e-9 -2e-9 3e-9 0 0 0 0.1 0.2 0.3 1.0000000000e-03 \n"
    "2 1 0 0 3.5e-03 0 0 0 0 0 0 0 0 0 1.2e-03 \n";

}  // namespace

TEST_CASE("LAMMPS dump: LIGGGHTS' usual column list is read", "[io]") {
  test::files::TempDir dir;
  test::files::write_text(dir / "l.dump", kLiggghtsDump);
  const auto frame = read_lammps_dump_frame(dir / "l.dump");
  const Packing& p = frame.packing;
  REQUIRE(p.size() == 3);
  CHECK(frame.timestep == 200000);
  CHECK(frame.lower == Vec3(-0.01, -0.01, 0.0));
  CHECK(frame.upper == Vec3(0.01, 0.01, 0.05));
  CHECK(frame.periodic == std::array<bool, 3>{false, false, false});
  CHECK_FALSE(frame.triclinic);
  // Written with 11 significant digits, each value parses to the nearest double of its text.
  CHECK(p.id == std::vector<std::int64_t>{3, 1, 2});
  CHECK(p.x[0] == Vec3(1e-3, -2e-3, 1.2e-3));
  CHECK(p.x[1] == Vec3(-4e-3, 3e-3, 1e-3));
  CHECK(p.r == std::vector<double>{1.2e-3, 1e-3, 1.2e-3});
  CHECK(p.species == std::vector<std::uint16_t>{0, 1, 0});
  CHECK(p.species_names == std::vector<std::string>{"1", "2"});
  CHECK(p.container == Container{});

  // With names for the types.
  const Packing named = read_lammps_dump(dir / "l.dump", {"L", "S"});
  CHECK(named.species_names == std::vector<std::string>{"L", "S"});
  CHECK(named.species == p.species);
  CHECK_THAT(test::input_error_message([&] { read_lammps_dump(dir / "l.dump", {"L"}); }),
             Contains("line 11") && Contains("type 2"));
}

TEST_CASE("LAMMPS dump: a real LIGGGHTS 3.8 dump with its usual columns, last of three frames",
          "[io]") {
  // Written by LIGGGHTS itself from data/liggghts-3-frames.in (the script is beside it).
  const auto frame = read_lammps_dump_frame(std::filesystem::path(BEADPACK_SOURCE_DIR) /
                                            "tests/unit/io/data/liggghts-3-frames.dump");
  const Packing& p = frame.packing;
  REQUIRE(p.size() == 3);
  CHECK(frame.timestep == 200);
  CHECK(frame.lower == Vec3(-0.01, -0.01, 0.0));
  CHECK(frame.upper == Vec3(0.01, 0.01, 0.02));
  CHECK(p.id == std::vector<std::int64_t>{1, 2, 3});
  CHECK(p.species == std::vector<std::uint16_t>{0, 1, 0});
  // The script's diameters 2, 1.5 and 2.5 mm; x and y untouched by the fall, z as printed.
  CHECK(p.r == std::vector<double>{0.001, 0.00075, 0.00125});
  CHECK(p.x[0] == Vec3(0.001, 0.002, 0.0029951));
  CHECK(p.x[1] == Vec3(-0.004, 0.003, 0.00499509));
  CHECK(p.x[2] == Vec3(0.003, -0.005, 0.0079951));
}

TEST_CASE("LAMMPS dump: the LIGGGHTS 3.8 pour in an 18 mm cylinder is read correctly", "[io]") {
  const auto frame = read_lammps_dump_frame(test::files::data_file("liggghts-pour-18mm.dump"));
  const Packing& p = frame.packing;
  REQUIRE(p.size() == 800);
  CHECK(frame.timestep == 152001);
  CHECK(frame.lower == Vec3(-0.011, -0.011, -0.001));
  CHECK(frame.upper == Vec3(0.011, 0.011, 0.065));
  CHECK(p.species_names == std::vector<std::string>{"1"});
  // First and last atom lines of the file, digit for digit.
  CHECK(p.id.front() == 1);
  CHECK(p.x.front() == Vec3(4.3067891840e-03, 2.4804044293e-03, 3.3945114699e-03));
  CHECK(p.r.front() == 1.2375000000e-03);
  CHECK(p.id.back() == 800);
  CHECK(p.x.back() == Vec3(-3.6348124990e-03, 1.1162036065e-03, 3.2634008569e-02));
  CHECK(p.r.back() == 1.0125000000e-03);
  CHECK(std::set<std::int64_t>(p.id.begin(), p.id.end()).size() == 800);
  // The data's README: diameters truncated to [2.0, 2.5] mm, in a cylinder of inner diameter
  // 18 mm on z = 0; soft spheres poke through the wall by "a few micrometres" (10 µm bound).
  const double poke = 10e-6;
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(p.r[i] >= 1.0e-3);
    CHECK(p.r[i] <= 1.25e-3);
    CHECK(std::hypot(p.x[i].x(), p.x[i].y()) + p.r[i] <= 9e-3 + poke);
    CHECK(p.x[i].z() - p.r[i] >= -poke);
  }
}

TEST_CASE("LAMMPS dump: columns in any order, unwrapped, without id or type", "[io]") {
  test::files::TempDir dir;
  test::files::write_text(
      dir / "o.dump",
      "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n0 1\n0 2\n0 3\n"
      "ITEM: ATOMS radius mass zu c_extra[1] yu xu\n"
      "0.1 7 0.3 -1 0.2 1.5\n"
      "0.2 7 0.6 -1 0.5 -0.25\n");
  const auto frame = read_lammps_dump_frame(dir / "o.dump");
  const Packing& p = frame.packing;
  REQUIRE(p.size() == 2);
  CHECK(frame.periodic == std::array<bool, 3>{true, true, false});
  CHECK(p.x[0] == Vec3(1.5, 0.2, 0.3));  // unwrapped: outside the periodic box, as written
  CHECK(p.x[1] == Vec3(-0.25, 0.5, 0.6));
  CHECK(p.r == std::vector<double>{0.1, 0.2});
  CHECK(p.id == std::vector<std::int64_t>{1, 2});
  CHECK(p.species == std::vector<std::uint16_t>{0, 0});
  CHECK(p.species_names == std::vector<std::string>{"1"});
}

TEST_CASE("LAMMPS dump: scaled coordinates go through the box bounds / diameter halves", "[io]") {
  test::files::TempDir dir;
  test::files::write_text(
      dir / "s.dump",
      "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n-0.01 0.01\n0 0.02\n"
      "0.005 0.045\nITEM: ATOMS type diameter id zs ys xs\n"
      "2 0.002 10 0.5 0.25 0\n"
      "1 0.003 11 1 1 0.75\n");
  const Packing p = read_lammps_dump(dir / "s.dump");
  REQUIRE(p.size() == 2);
  // x = lo + s (hi - lo), each product exact or within one rounding.
  CHECK_THAT(p.x[0].x(), WithinRel(-0.01, tol::few_ulp));
  CHECK_THAT(p.x[0].y(), WithinRel(0.005, tol::few_ulp));
  CHECK_THAT(p.x[0].z(), WithinRel(0.025, tol::few_ulp));
  CHECK_THAT(p.x[1].x(), WithinRel(0.005, tol::few_ulp));
  CHECK_THAT(p.x[1].y(), WithinRel(0.02, tol::few_ulp));
  CHECK_THAT(p.x[1].z(), WithinRel(0.045, tol::few_ulp));
  CHECK(p.r == std::vector<double>{0.001, 0.0015});
  CHECK(p.id == std::vector<std::int64_t>{10, 11});
  CHECK(p.species == std::vector<std::uint16_t>{1, 0});
}

TEST_CASE("LAMMPS dump: the last of several frames / UNITS and TIME sections skipped", "[io]") {
  test::files::TempDir dir;
  const std::string frame1 =
      "ITEM: UNITS\nsi\nITEM: TIME\n0.5\nITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n1\n"
      "ITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 0.5 "
      "0.1\n";
  const std::string frame2 =
      "ITEM: TIMESTEP\n200\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS xy xz yz pp ff ff\n0 1 0\n0 "
      "1 0\n0 2 0\n"
      "ITEM: ATOMS id type x y z radius\n4 3 0.1 0.2 0.3 0.05\n5 1 0.4 0.5 0.6 0.07\n\n";
  test::files::write_text(dir / "m.dump", frame1 + "\n" + frame2);
  const auto frame = read_lammps_dump_frame(dir / "m.dump");
  CHECK(frame.timestep == 200);
  CHECK(frame.triclinic);
  CHECK(frame.periodic == std::array<bool, 3>{true, false, false});
  CHECK(frame.upper == Vec3(1, 1, 2));
  REQUIRE(frame.packing.size() == 2);
  CHECK(frame.packing.id == std::vector<std::int64_t>{4, 5});
  CHECK(frame.packing.species_names == std::vector<std::string>{"1", "2", "3"});
  CHECK(frame.packing.species == std::vector<std::uint16_t>{2, 0});
}

TEST_CASE("LAMMPS dump writer: header items, periodic flags and a box around every sphere",
          "[io]") {
  Packing p;
  p.container = Container::box(Vec3(1, 2, 3), {true, false, false});
  p.species_names = {"L", "S"};
  p.add(Vec3(0.5, 1.0, 2.95), 0.125, 1);  // pokes 0.075 over the box top
  p.add(Vec3(0.25, 0.5, 1.5), 0.5, 0);
  CHECK(packing_to_dump(p, 7) ==
        "ITEM: TIMESTEP\n7\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp ff ff\n"
        "0 1\n0 2\n0 3.075\n"
        "ITEM: ATOMS id type x y z radius\n"
        "1 2 0.5 1 2.95 0.125\n"
        "2 1 0.25 0.5 1.5 0.5\n");

  // A container never set (as after reading a CSV): the spheres alone make the box.
  Packing loose;
  loose.species_names = {"A"};
  loose.add(Vec3(5, 6, 7), 0.5, 0);
  CHECK_THAT(packing_to_dump(loose),
             Contains("ITEM: BOX BOUNDS ff ff ff\n4.5 5.5\n5.5 6.5\n6.5 7.5\n"));

  // A cylinder: its bounding box.
  Packing cylinder;
  cylinder.container = Container::cylinder(0.018, 0.05);
  cylinder.species_names = {"A"};
  cylinder.add(Vec3(0, 0, 0.001), 0.001, 0);
  CHECK_THAT(packing_to_dump(cylinder), Contains("ff ff ff\n-0.009 0.009\n-0.009 0.009\n0 0.05\n"));
}

TEST_CASE("LAMMPS dump: LIGGGHTS 3.8 reads our dump and writes back the same spheres", "[io]") {
  if (std::system("command -v liggghts > /dev/null 2>&1") != 0) {
    WARN("liggghts is not installed: the interoperability check is skipped");
    return;
  }
  test::files::TempDir dir;
  Rng rng(2718);
  Packing p;
  p.container = Container::cylinder(0.018, 0.02);
  p.species_names = {"L", "S"};
  for (int i = 0; i < 50; ++i) {
    const double angle = rng.uniform(0.0, 6.283185307179586);
    const double radius = 0.008 * std::sqrt(rng.uniform());
    p.add(Vec3(radius * std::cos(angle), radius * std::sin(angle), rng.uniform(0.001, 0.019)),
          rng.uniform(0.0005, 0.001), static_cast<std::uint16_t>(rng.below(2)));
  }
  write_lammps_dump(dir / "ours.dump", p, 0);
  // LIGGGHTS takes the box from the dump; %.17g writes every double so that it reads back
  // to the same bits.
  test::files::write_text(
      dir / "in.read",
      "atom_style granular\natom_modify map array\nboundary f f f\nunits si\n"
      "region reg block -0.01 0.01 -0.01 0.01 0 0.02 units box\ncreate_box 2 reg\n"
      "read_dump ours.dump 0 x y z radius box yes add yes\n"
      "write_dump all custom back.dump id type x y z radius modify format "
      "\"%d %d %.17g %.17g %.17g %.17g\"\n");
  const std::string command =
      "cd '" + dir.path().string() + "' && liggghts -in in.read > liggghts.out 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  const auto back = read_lammps_dump_frame(dir / "back.dump", p.species_names);
  CHECK(back.lower == Vec3(-0.009, -0.009, 0.0));
  CHECK(back.upper.z() == 0.02);
  // "add yes" gives new ids 1..N in snapshot order, as ours were.
  CHECK(test::same_spheres(back.packing, p));
}
