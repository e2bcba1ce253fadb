// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "io/LammpsDump.hpp"
#include "io/PackingCsv.hpp"
#include "io/PackingFile.hpp"
#include "support/Files.hpp"
#include "unit/io/IoTestSupport.hpp"

using namespace beadpack;
using Catch::Matchers::Contains;

namespace {

const std::string kCsvHeader = "id,species,x,y,z,r\n";
const std::string kCsv =
    kCsvHeader + "1,L,0.001,0.002,0.003,0.001\n2,S,-0.004,0.005,0.006,0.0005\n";

const std::string kDumpHead =
    "ITEM: TIMESTEP\n1000\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff ff ff\n-0.01 0.01\n-0.01 "
    "0.01\n0 0.05\n";
const std::string kDumpColumns = "ITEM: ATOMS id type x y z radius\n";
const std::string kDump = kDumpHead + kDumpColumns +
                          "1 1 0.001 0.002 0.003 0.001\n"
                          "2 2 -0.004 0.005 0.006 0.0005\n"
                          "3 1 0.002 -0.003 0.004 0.001\n";

struct BadFile {
  const char* what;
  std::string content;
  std::vector<std::string> expected;  // pieces the message must hold (besides the file name)
};

std::string with_line(const std::string& text, int line_number, const std::string& replacement) {
  std::string out;
  std::size_t start = 0;
  for (int line = 1; start <= text.size(); ++line) {
    const auto end = text.find('\n', start);
    if (end == std::string::npos) break;
    out += line == line_number ? replacement : text.substr(start, end - start);
    out += '\n';
    start = end + 1;
  }
  return out;
}

void check_bad_files(const std::vector<BadFile>& table, const std::string& extension,
                     const std::function<void(const std::filesystem::path&)>& read) {
  test::files::TempDir dir;
  for (const auto& bad : table) {
    INFO(bad.what);
    const auto path = dir / (std::string("bad") + extension);
    test::files::write_text(path, bad.content);
    const std::string message = test::input_error_message([&] { read(path); });
    INFO(message);
    CHECK_THAT(message, Contains(path.string()));
    for (const auto& piece : bad.expected) CHECK_THAT(message, Contains(piece));
  }
}

}  // namespace

TEST_CASE("packing file: CSV and dump told apart by content, not by name", "[io]") {
  test::files::TempDir dir;
  test::files::write_text(dir / "csv.dump", kCsv);
  test::files::write_text(dir / "dump.csv", kDump);
  const Packing csv = read_packing_file(dir / "csv.dump");
  const Packing dump = read_packing_file(dir / "dump.csv", {"L", "S"});
  CHECK(csv.species_names == std::vector<std::string>{"L", "S"});
  CHECK(dump.size() == 3);
  CHECK(dump.species_names == std::vector<std::string>{"L", "S"});
  CHECK(dump.x[1] == csv.x[1]);
  const auto message = test::input_error_message([&] {
    test::files::write_text(dir / "other.txt", "x y z r\n1 2 3 4\n");
    read_packing_file(dir / "other.txt");
  });
  CHECK_THAT(message,
             Contains("other.txt") && Contains("id,species,x,y,z,r") && Contains("ITEM: TIMESTEP"));
  CHECK_THAT(test::input_error_message([&] { read_packing_file(dir / "missing.csv"); }),
             Contains("missing.csv") && Contains("No such file"));
  CHECK_THAT(test::input_error_message([&] { read_packing_file(dir.path()); }), Contains("folder"));
}

TEST_CASE("packing file: the writer follows the extension", "[io]") {
  test::files::TempDir dir;
  const Packing p = test::random_packing(5, 20);
  write_packing_file(dir / "a.csv", p);
  write_packing_file(dir / "a.DUMP", p);
  write_packing_file(dir / "a.lammpstrj", p);
  write_packing_file(dir / "a.vtk", p);
  CHECK(test::files::read_text(dir / "a.csv") == packing_to_csv(p));
  CHECK(test::files::read_text(dir / "a.DUMP") == packing_to_dump(p));
  CHECK(test::files::read_text(dir / "a.lammpstrj") == packing_to_dump(p));
  CHECK(test::files::read_text(dir / "a.vtk").starts_with("# vtk DataFile Version 3.0\n"));
  CHECK(test::same_spheres(read_packing_file(dir / "a.lammpstrj", p.species_names), p));
  CHECK_THAT(test::input_error_message([&] { write_packing_file(dir / "a.xyz", p); }),
             Contains("a.xyz") && Contains(".csv") && Contains(".vtk"));
  CHECK_FALSE(std::filesystem::exists(dir / "a.xyz"));
  // No temporary file is left beside the results.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path()))
    ++files;
  CHECK(files == 4);
}

TEST_CASE("packing CSV: each malformed file is an InputError naming the line and value", "[io]") {
  const std::string h = kCsvHeader;
  const std::vector<BadFile> table{
      {"empty", "", {"empty file", "id,species,x,y,z,r"}},
      {"blank lines only", "\n  \n\n", {"empty file"}},
      {"missing column r", "id,species,x,y,z\n1,L,0,0,0\n", {"line 1", "no column 'r'"}},
      {"missing column species", "id,x,y,z,r\n1,0,0,0,1\n", {"line 1", "'species'"}},
      {"column twice", "id,species,x,y,z,r,x\n1,L,0,0,0,1,0\n", {"line 1", "'x' twice"}},
      {"non-numeric", h + "1,L,abc,0,0,0.001\n", {"line 2", "column 'x'", "'abc'"}},
      {"nan", h + "1,L,0,nan,0,0.001\n", {"line 2", "column 'y'", "'nan'"}},
      {"inf", h + "1,L,0,0,0,inf\n", {"line 2", "column 'r'", "'inf'"}},
      {"overflow", h + "1,L,0,0,1e999,0.001\n", {"line 2", "column 'z'", "'1e999'"}},
      {"trailing garbage", h + "1,L,0,0,0,0.001x\n", {"line 2", "'0.001x'"}},
      {"space inside a number", h + "1,L,0. 5,0,0,0.001\n", {"line 2", "'0. 5'"}},
      {"hex float", h + "1,L,0x1p-3,0,0,0.001\n", {"line 2", "'0x1p-3'"}},
      {"negative radius", h + "1,L,0,0,0,-0.001\n", {"line 2", "'-0.001'", "> 0"}},
      {"zero radius", h + "1,L,0,0,0,0\n", {"line 2", "> 0"}},
      {"id not an integer", h + "1.5,L,0,0,0,0.001\n", {"line 2", "column 'id'", "'1.5'"}},
      {"empty species", h + "1,,0,0,0,0.001\n", {"line 2", "species"}},
      {"duplicate id",
       h + "1,L,0,0,0,1\n2,L,1,0,0,1\n1,L,2,0,0,1\n",
       {"line 4", "duplicate id 1", "line 2"}},
      {"too few fields", h + "1,L,0,0\n", {"line 2", "4 fields", "6"}},
      {"too many fields", h + "1,L,0,0,0,1,9\n", {"line 2", "7 fields"}},
      {"empty line of commas", h + ",,,,,\n", {"line 2", "column 'id'"}},
      {"binary byte", h + "1,L,0\x01,0,0,1\n", {"line 2", "0x01", "not text"}},
      {"NUL byte",
       std::string("id,species,x,y,z,r\n1,L,0,0,0,1\n2,L,0,0\0,0,1\n", 43),
       {"line 3", "0x00"}},
      {"last line cut", h + "1,L,0,0,0,0.001\n2,L,0,0,0,0.00", {"line 3", "truncated"}},
      {"a dump header as data", h + "ITEM: TIMESTEP\n", {"line 2", "1 fields"}},
  };
  check_bad_files(table, ".csv", [](const auto& path) { read_packing_csv(path); });
  check_bad_files(table, ".csv", [](const auto& path) { read_packing_file(path); });
}

TEST_CASE("LAMMPS dump: each malformed file is an InputError naming the line and value", "[io]") {
  const std::string& d = kDump;
  const std::vector<BadFile> table{
      {"empty", "", {"empty file", "ITEM: TIMESTEP"}},
      {"not a dump", "hello world\n", {"line 1", "'hello world'", "LAMMPS dump"}},
      {"timestep not an integer", with_line(d, 2, "1e3"), {"line 2", "TIMESTEP", "'1e3'"}},
      {"count not an integer", with_line(d, 4, "three"), {"line 4", "NUMBER OF ATOMS", "'three'"}},
      {"negative count", with_line(d, 4, "-3"), {"line 4", "-3"}},
      {"count too small", with_line(d, 4, "2"), {"line 12", "more atom lines", "line 4"}},
      {"count too large",
       with_line(d, 4, "4"),
       {"line 12", "ends after 3 of the 4 atoms", "line 4"}},
      {"count far too large",
       with_line(d, 4, "4000000000000"),
       {"ends after 3 of the 4000000000000"}},
      {"box line short", with_line(d, 7, "-0.01"), {"line 7", "BOX BOUNDS", "'-0.01'"}},
      {"box bound nan", with_line(d, 8, "0 nan"), {"line 8", "'0 nan'"}},
      {"box inverted", with_line(d, 8, "0.05 0"), {"line 8", "exceeds"}},
      {"box flag", with_line(d, 5, "ITEM: BOX BOUNDS ff qq ff"), {"line 5", "'qq'"}},
      {"box flags missing one",
       with_line(d, 5, "ITEM: BOX BOUNDS ff ff"),
       {"line 5", "three boundary flags"}},
      {"no radius column",
       with_line(d, 9, "ITEM: ATOMS id type x y z"),
       {"line 9", "'radius'", "diameter"}},
      {"no y column", with_line(d, 9, "ITEM: ATOMS id type x z radius"), {"line 9", "'y'"}},
      {"column twice",
       with_line(d, 9, "ITEM: ATOMS id type x y z x radius"),
       {"line 9", "'x' twice"}},
      {"non-numeric x",
       with_line(d, 11, "2 2 abc 0.005 0.006 0.0005"),
       {"line 11", "column 'x'", "'abc'"}},
      {"inf z", with_line(d, 11, "2 2 0 0.005 -inf 0.0005"), {"line 11", "column 'z'", "'-inf'"}},
      {"nan radius",
       with_line(d, 11, "2 2 0 0.005 0.006 nan"),
       {"line 11", "column 'radius'", "'nan'"}},
      {"negative radius",
       with_line(d, 11, "2 2 0 0.005 0.006 -0.0005"),
       {"line 11", "'-0.0005'", "> 0"}},
      {"zero radius", with_line(d, 12, "3 1 0 0 0 0e0"), {"line 12", "'0e0'"}},
      {"id not an integer", with_line(d, 10, "x1 1 0 0 0 0.001"), {"line 10", "column 'id'"}},
      {"type zero", with_line(d, 10, "1 0 0 0 0 0.001"), {"line 10", "column 'type'", "'0'"}},
      {"type too large", with_line(d, 10, "1 70000 0 0 0 0.001"), {"line 10", "'70000'"}},
      {"duplicate id",
       with_line(d, 12, "1 1 0 0 0 0.001"),
       {"line 12", "duplicate id 1", "line 10"}},
      {"too few fields", with_line(d, 11, "2 2 0 0.005"), {"line 11", "4 fields", "6 columns"}},
      {"too many fields", with_line(d, 11, "2 2 0 0.005 0.006 0.0005 1"), {"line 11", "7 fields"}},
      {"blank atom line", with_line(d, 11, ""), {"line 11", "0 fields"}},
      {"atoms before count", kDumpColumns + "1 1 0 0 0 1\n", {"line 1", "before ITEM: TIMESTEP"}},
      {"atoms before box",
       "ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n1\nITEM: ATOMS x y z radius\n0 0 0 1\n",
       {"line 5", "before ITEM: BOX BOUNDS"}},
      {"no atoms section", kDumpHead, {"line 8", "before its ITEM: ATOMS"}},
      {"header value missing",
       "ITEM: TIMESTEP\nITEM: NUMBER OF ATOMS\n1\n",
       {"line 2", "values of ITEM: TIMESTEP"}},
      {"second frame cut after its timestep",
       d + "ITEM: TIMESTEP\n2000\n",
       {"line 14", "frame begun on line 13"}},
      {"next frame starts early", with_line(d, 4, "5") + d, {"line 13", "after 3 of the 5 atoms"}},
      {"binary byte", d.substr(0, 40) + "\x7f" + d.substr(40), {"line 3", "0x7f", "character 21"}},
      {"last line cut", d.substr(0, d.size() - 3), {"line 12", "truncated"}},
  };
  check_bad_files(table, ".dump", [](const auto& path) { read_lammps_dump(path); });
  check_bad_files(table, ".dump", [](const auto& path) { read_packing_file(path); });
}

TEST_CASE("packing files cut short anywhere are refused (dump) or end at a whole line (CSV)",
          "[io]") {
  test::files::TempDir dir;
  const auto path = dir / "cut";
  // Every proper prefix of a dump lacks atoms, an item or the final newline.
  for (std::size_t length = 0; length < kDump.size(); ++length) {
    test::files::write_text(path, kDump.substr(0, length));
    INFO("dump cut at byte " << length);
    CHECK_THAT(test::input_error_message([&] { read_lammps_dump(path); }),
               Contains("'" + path.string() + "'"));
    CHECK_THAT(test::input_error_message([&] { read_packing_file(path); }),
               Contains(path.string()));
  }
  // The real LIGGGHTS file cut after each header line and every 9th atom line (every line
  // would only repeat the same path at 100 kB of disk writes per cut).
  const std::string real =
      test::files::read_text(test::files::data_file("liggghts-pour-18mm.dump"));
  std::size_t lines = 0;
  for (std::size_t end = real.find('\n'); end + 1 < real.size(); end = real.find('\n', end + 1)) {
    ++lines;
    if (lines > 12 && lines % 9 != 0) continue;
    test::files::write_text(path, real.substr(0, end + 1));
    INFO("real dump cut after line " << lines);
    CHECK_THAT(test::input_error_message([&] { read_lammps_dump(path); }), Contains("line "));
  }
  CHECK(lines == 808);
  // A CSV holds no count, so a cut at a line end is a shorter, valid packing; a cut inside
  // a line is always refused (the last line then has no newline).
  const std::string csv = packing_to_csv(test::random_packing(3, 8));
  for (std::size_t length = 0; length < csv.size(); ++length) {
    const std::string prefix = csv.substr(0, length);
    test::files::write_text(path, prefix);
    INFO("CSV cut at byte " << length);
    if (!prefix.empty() && prefix.back() == '\n') {
      const auto rows =
          static_cast<std::size_t>(std::count(prefix.begin(), prefix.end(), '\n')) - 1;
      CHECK(read_packing_csv(path).size() == rows);
    } else {
      CHECK_THAT(test::input_error_message([&] { read_packing_csv(path); }),
                 Contains(path.string()));
    }
  }
}

TEST_CASE("random bytes and random edits never crash the readers", "[io]") {
  test::files::TempDir dir;
  const auto path = dir / "noise";
  Rng rng(20260417);
  const auto readers = std::vector<std::function<void()>>{[&] { read_packing_file(path); },
                                                          [&] { read_packing_csv(path); },
                                                          [&] { read_lammps_dump(path); }};
  // Uniform random bytes: never a packing.
  for (int file = 0; file < 30; ++file) {
    std::string bytes(1 + rng.below(4000), '\0');
    for (char& c : bytes) c = static_cast<char>(rng.below(256));
    test::files::write_text(path, bytes);
    for (const auto& read : readers)
      CHECK_THAT(test::input_error_message(read), Contains(path.string()));
  }
  // Random text from the formats' own alphabet, behind a valid header: parses or is refused.
  const std::string alphabet = "0123456789.,-+eE ITEM:ATOMSxyzradius\n\n\n\tnaif";
  for (int file = 0; file < 120; ++file) {
    std::string text = file % 2 == 0 ? kCsvHeader : kDumpHead + kDumpColumns;
    const auto extra = rng.below(600);
    for (std::uint64_t k = 0; k < extra; ++k) text.push_back(alphabet[rng.below(alphabet.size())]);
    text.push_back('\n');
    test::files::write_text(path, text);
    for (const auto& read : readers) {
      try {
        read();
      } catch (const InputError&) {
      }
    }
  }
  // Single-byte edits of good files: any result, as long as it is a packing or an InputError;
  // a packing read must pass the readers' own checks (finite, radius > 0).
  for (int edit = 0; edit < 300; ++edit) {
    std::string text = edit % 2 == 0 ? kCsv : kDump;
    text[rng.below(text.size())] = static_cast<char>(rng.below(256));
    test::files::write_text(path, text);
    try {
      const Packing p = read_packing_file(path);
      for (std::size_t i = 0; i < p.size(); ++i) {
        CHECK(std::isfinite(p.x[i].x() + p.x[i].y() + p.x[i].z()));
        CHECK(p.r[i] > 0.0);
        CHECK(p.species[i] < p.species_names.size());
      }
    } catch (const InputError&) {
    }
  }
}
