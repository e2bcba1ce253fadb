// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cstring>

#include "io/LammpsDump.hpp"
#include "io/PackingCsv.hpp"
#include "support/Files.hpp"
#include "unit/io/IoTestSupport.hpp"

using namespace beadpack;
using Catch::Matchers::Contains;

TEST_CASE("packing CSV: exact header, one line per sphere, shortest round-trip numbers", "[io]") {
  Packing p;
  p.species_names = {"L", "S"};
  p.add(Vec3(0.1, -2.5e-3, 0.0), 1.25e-3, 0);
  p.add(Vec3(1.0 / 3.0, 0.0, -0.0), 1e-3, 1);
  // 1/3 needs 17 significant digits to come back; -0 keeps its sign.
  CHECK(packing_to_csv(p) ==
        "id,species,x,y,z,r\n"
        "1,L,0.1,-0.0025,0,0.00125\n"
        "2,S,0.3333333333333333,0,-0,0.001\n");
}

TEST_CASE("packing CSV: write then read gives the same spheres bit for bit", "[io]") {
  test::files::TempDir dir;
  const Packing p = test::random_packing(20260101, 500);
  write_packing_csv(dir / "p.csv", p);
  const Packing back = read_packing_csv(dir / "p.csv");
  CHECK(test::same_spheres(back, p));
  CHECK(back.container == Container{});  // not in the file: left for the caller
}

TEST_CASE("packing CSV: any finite bit pattern survives the round trip", "[io]") {
  // Raw random bits cover subnormals, huge exponents and 17-digit mantissas.
  Rng rng(7);
  Packing p;
  p.species_names = {"A"};
  while (p.size() < 2000) {
    double v[4];
    for (double& value : v) {
      const std::uint64_t bits = rng.next_u64();
      std::memcpy(&value, &bits, sizeof value);
    }
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) ||
        !std::isfinite(v[3]) || v[3] == 0.0) {
      continue;
    }
    p.add(Vec3(v[0], v[1], v[2]), std::abs(v[3]), 0);
  }
  test::files::TempDir dir;
  write_packing_csv(dir / "bits.csv", p);
  CHECK(test::same_spheres(read_packing_csv(dir / "bits.csv"), p));
}

TEST_CASE("packing CSV -> LAMMPS dump -> CSV is bit-exact", "[io]") {
  test::files::TempDir dir;
  const Packing p = test::random_packing(42, 1000);
  write_packing_csv(dir / "a.csv", p);
  const Packing from_csv = read_packing_csv(dir / "a.csv");
  write_lammps_dump(dir / "a.dump", from_csv, 12345);
  const auto frame = read_lammps_dump_frame(dir / "a.dump", from_csv.species_names);
  CHECK(frame.timestep == 12345);
  write_packing_csv(dir / "b.csv", frame.packing);
  CHECK(test::files::read_text(dir / "b.csv") == test::files::read_text(dir / "a.csv"));
  CHECK(test::same_spheres(frame.packing, p));
}

TEST_CASE("packing CSV: species names in order of first appearance", "[io]") {
  test::files::TempDir dir;
  test::files::write_text(
      dir / "s.csv",
      "id,species,x,y,z,r\n7,small,0,0,0,1e-3\n3,large,1,0,0,2e-3\n9,small,2,0,0,1e-3\n");
  const Packing p = read_packing_csv(dir / "s.csv");
  REQUIRE(p.size() == 3);
  CHECK(p.species_names == std::vector<std::string>{"small", "large"});
  CHECK(p.species == std::vector<std::uint16_t>{0, 1, 0});
  CHECK(p.id == std::vector<std::int64_t>{7, 3, 9});
  CHECK(p.x[1] == Vec3(1, 0, 0));
  CHECK(p.r[1] == 2e-3);
}

TEST_CASE("packing CSV: tolerant of column order, extra columns, blanks, comments, CRLF, BOM",
          "[io]") {
  test::files::TempDir dir;
  test::files::write_text(dir / "t.csv",
                          "\xEF\xBB\xBF# written by hand\r\n"
                          " r , z ,y,x, species ,note,id\r\n"
                          "\r\n"
                          "0.5, 3 ,2,1,\"L\",anything,+4\r\n"
                          "# a comment between rows\n"
                          "0.25,6,5,4,S,,5\n");
  const Packing p = read_packing_csv(dir / "t.csv");
  REQUIRE(p.size() == 2);
  CHECK(p.x[0] == Vec3(1, 2, 3));
  CHECK(p.x[1] == Vec3(4, 5, 6));
  CHECK(p.r == std::vector<double>{0.5, 0.25});
  CHECK(p.id == std::vector<std::int64_t>{4, 5});
  CHECK(p.species_names == std::vector<std::string>{"L", "S"});

  // A diameter column instead of r holds twice the radius.
  test::files::write_text(dir / "d.csv", "id,species,x,y,z,diameter\n1,L,0,0,0,0.003\n");
  CHECK(read_packing_csv(dir / "d.csv").r[0] == 0.0015);
  // Only a header: a packing of no spheres.
  test::files::write_text(dir / "h.csv", "id,species,x,y,z,r\n");
  CHECK(read_packing_csv(dir / "h.csv").size() == 0);
}

TEST_CASE("packing CSV: species names that CSV cannot hold are refused on write", "[io]") {
  for (const std::string bad : {"", "a,b", "say \"x\"", " L", "L ", "tab\there"}) {
    Packing p;
    p.species_names = {bad};
    p.add(Vec3(0, 0, 0), 1e-3, 0);
    CHECK_THAT(test::input_error_message([&] { packing_to_csv(p); }), Contains("species name"));
  }
}
