// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "io/PackingFile.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numeric>
#include <system_error>

#include "core/Errors.hpp"
#include "io/LammpsDump.hpp"
#include "io/PackingCsv.hpp"
#include "io/Vtk.hpp"

namespace beadpack {
namespace packing_text {

namespace {

bool is_control(unsigned char c) {
  return (c < 0x20 && c != '\t' && c != '\r' && c != '\n') || c == 0x7f;
}

std::string read_whole(const std::filesystem::path& path, const std::string& name,
                       std::size_t limit) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError("cannot read '" + name + "': it is a folder, not a packing file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + name + "': " + std::strerror(errno));
  std::string text;
  const auto size = std::filesystem::file_size(path, error);
  if (!error) text.reserve(std::min<std::uintmax_t>(size, limit));
  // Read in large blocks: no per-character stream overhead, and works for pipes too.
  char block[1 << 16];
  while (text.size() < limit && in) {
    in.read(block,
            static_cast<std::streamsize>(std::min<std::size_t>(sizeof block, limit - text.size())));
    text.append(block, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError("cannot read '" + name + "': read failed");
  return text;
}

}  // namespace

TextFile::TextFile(const std::filesystem::path& path)
    : m_name(path.string()), m_text(read_whole(path, m_name, std::string::npos)) {
  // A UTF-8 byte-order mark (spreadsheet exports) is not content.
  if (m_text.starts_with("\xEF\xBB\xBF")) m_offset = 3;
  const auto begin = m_text.begin() + static_cast<std::ptrdiff_t>(m_offset);
  const auto bad = std::find_if(begin, m_text.end(),
                                [](char c) { return is_control(static_cast<unsigned char>(c)); });
  if (bad != m_text.end()) {
    const auto line = 1 + std::count(begin, bad, '\n');
    const auto line_start =
        std::find(std::make_reverse_iterator(bad), std::make_reverse_iterator(begin), '\n').base();
    char code[8];
    std::snprintf(code, sizeof code, "0x%02x",
                  static_cast<unsigned>(static_cast<unsigned char>(*bad)));
    fail_at(line, "byte " + std::string(code) + " at character " +
                      std::to_string(bad - line_start + 1) +
                      " is not text: this is not a CSV or LAMMPS dump file");
  }
  // Every writer ends its last line; a last line without a newline is a cut-off file, and the
  // cut may have shortened a number into another valid number.
  const auto last_newline = m_text.rfind('\n');
  const auto tail_start = last_newline == std::string::npos ? m_offset : last_newline + 1;
  if (!is_blank(std::string_view(m_text).substr(tail_start))) {
    const auto line = 1 + std::count(begin, m_text.end(), '\n');
    fail_at(line,
            "the last line has no end-of-line: the file looks truncated (every line of a packing "
            "file ends with a newline)");
  }
}

bool TextFile::next_line(std::string_view& line) {
  if (m_offset >= m_text.size()) return false;
  const char* start = m_text.data() + m_offset;
  const std::size_t left = m_text.size() - m_offset;
  const auto* newline = static_cast<const char*>(std::memchr(start, '\n', left));
  const bool terminated = newline != nullptr;
  const std::size_t length = terminated ? static_cast<std::size_t>(newline - start) : left;
  m_offset += length + (terminated ? 1 : 0);
  ++m_line;
  line = std::string_view(start, length);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return true;
}

void TextFile::fail(std::string_view what) const { fail_at(m_line, what); }

void TextFile::fail_at(std::int64_t line, std::string_view what) const {
  throw InputError("'" + m_name + "' line " + std::to_string(line) + ": " + std::string(what));
}

void TextFile::fail_file(std::string_view what) const {
  throw InputError("'" + m_name + "': " + std::string(what));
}

std::optional<double> parse_finite(std::string_view token) {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-' && token[1] != '+')
    token.remove_prefix(1);
  double value = 0.0;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  if (result.ec != std::errc() || result.ptr != token.data() + token.size() ||
      !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> parse_integer(std::string_view token) {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-' && token[1] != '+')
    token.remove_prefix(1);
  std::int64_t value = 0;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  if (result.ec != std::errc() || result.ptr != token.data() + token.size()) return std::nullopt;
  return value;
}

std::string_view trim(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

bool is_blank(std::string_view text) { return trim(text).empty(); }

void split_whitespace(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i == n) break;
    const std::size_t start = i;
    while (i < n && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    fields.emplace_back(line.data() + start, i - start);
  }
}

std::string quote_token(std::string_view token) {
  constexpr std::size_t shown = 40;
  std::string out("'");
  for (std::size_t i = 0; i < token.size() && i < shown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(static_cast<char>(c));
    } else {
      char code[8];
      std::snprintf(code, sizeof code, "\\x%02x", static_cast<unsigned>(c));
      out.append(code);
    }
  }
  if (token.size() > shown) out.append("...");
  out.push_back('\'');
  return out;
}

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void append_integer(std::string& out, std::int64_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void check_unique_ids(const TextFile& file, const std::vector<std::int64_t>& ids,
                      const std::vector<std::int64_t>& lines) {
  // The usual case, ids 1..N in any order, needs only a bitmap.
  const auto n = static_cast<std::int64_t>(ids.size());
  std::vector<char> seen(ids.size() + 1, 0);
  bool dense = true;
  for (const auto id : ids) {
    if (id < 1 || id > n || seen[static_cast<std::size_t>(id)] != 0) {
      dense = false;
      break;
    }
    seen[static_cast<std::size_t>(id)] = 1;
  }
  if (dense) return;
  std::vector<std::size_t> order(ids.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Stable, so the first of two equal ids is the earlier line.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
  // In each run of equal ids the first is the original and the second its earliest repeat;
  // report the repeat that comes first in the file.
  std::size_t first_bad = ids.size();
  std::size_t first_bad_original = 0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const bool repeat = ids[order[k]] == ids[order[k - 1]];
    const bool starts_run = k == 1 || ids[order[k - 1]] != ids[order[k - 2]];
    if (repeat && starts_run && order[k] < first_bad) {
      first_bad = order[k];
      first_bad_original = order[k - 1];
    }
  }
  if (first_bad < ids.size()) {
    file.fail_at(lines[first_bad],
                 "duplicate id " + std::to_string(ids[first_bad]) + " (already used on line " +
                     std::to_string(lines[first_bad_original]) + "): ids must be unique");
  }
}

}  // namespace packing_text

PackingFormat packing_format_for_path(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".csv") return PackingFormat::Csv;
  if (extension == ".dump" || extension == ".lammpstrj" || extension == ".lammps")
    return PackingFormat::LammpsDump;
  if (extension == ".vtk") return PackingFormat::Vtk;
  throw InputError(
      "cannot tell the format of '" + path.string() + "' from its extension '" + extension +
      "': allowed are .csv (id,species,x,y,z,r), .dump/.lammpstrj/.lammps (LAMMPS text dump) "
      "and .vtk (legacy VTK polydata)");
}

PackingFormat packing_format_of_file(const std::filesystem::path& path) {
  // Only the head is needed to tell the formats apart; the chosen reader reads the whole file.
  const std::string name = path.string();
  const std::string head = packing_text::read_whole(path, name, 1 << 16);
  std::string_view rest(head);
  if (rest.starts_with("\xEF\xBB\xBF")) rest.remove_prefix(3);
  std::string_view first;
  std::int64_t first_line = 0;
  for (std::int64_t line_number = 1; !rest.empty(); ++line_number) {
    const auto end = rest.find('\n');
    const auto line = packing_text::trim(rest.substr(0, end));
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
    if (!line.empty() && !line.starts_with('#')) {
      first = line;
      first_line = line_number;
      break;
    }
  }
  if (first.starts_with("ITEM:")) return PackingFormat::LammpsDump;
  if (first.find(',') != std::string_view::npos) return PackingFormat::Csv;
  // Both readers would fail; the message says what either format needs.
  const std::string allowed =
      "allowed are CSV with the header 'id,species,x,y,z,r' and LAMMPS/LIGGGHTS text dumps "
      "beginning 'ITEM: "
      "TIMESTEP'";
  if (first.empty()) throw InputError("'" + name + "': empty file, not a packing: " + allowed);
  throw InputError("'" + name + "' line " + std::to_string(first_line) + ": " +
                   packing_text::quote_token(first) +
                   " begins neither a packing CSV nor a LAMMPS dump: " + allowed);
}

Packing read_packing_file(const std::filesystem::path& path,
                          const std::vector<std::string>& dump_type_names) {
  if (packing_format_of_file(path) == PackingFormat::LammpsDump)
    return read_lammps_dump(path, dump_type_names);
  return read_packing_csv(path);
}

void write_packing_file(const std::filesystem::path& path, const Packing& packing) {
  switch (packing_format_for_path(path)) {
    case PackingFormat::Csv:
      write_packing_csv(path, packing);
      return;
    case PackingFormat::LammpsDump:
      write_lammps_dump(path, packing);
      return;
    case PackingFormat::Vtk:
      write_vtk(path, packing);
      return;
  }
}

}  // namespace beadpack
