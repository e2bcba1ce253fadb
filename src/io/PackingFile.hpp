// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/Packing.hpp"

namespace beadpack {

/// The packing file formats beadpack reads or writes.
enum class PackingFormat {
  Csv,         ///< `id,species,x,y,z,r` (io/PackingCsv.hpp); read and write
  LammpsDump,  ///< LAMMPS/LIGGGHTS text dump (io/LammpsDump.hpp); read and write
  Vtk,         ///< legacy VTK polydata for ParaView/OVITO (io/Vtk.hpp); write only
};

/// The format an output path asks for by its extension (case-insensitive): .csv; .dump,
/// .lammpstrj or .lammps; .vtk. InputError naming the path and the allowed extensions otherwise.
PackingFormat packing_format_for_path(const std::filesystem::path& path);

/// The format of a packing file to be read, told by content: the first non-blank line
/// starting `ITEM:` is a dump, one holding a comma is CSV. InputError naming the file (and the
/// line) for anything else.
PackingFormat packing_format_of_file(const std::filesystem::path& path);

/// Reads a CSV packing or a LAMMPS/LIGGGHTS dump, told apart by content
/// (packing_format_of_file; a CSV header is then checked).
/// `dump_type_names[t - 1]` names dump type t (empty: types are named "1", "2", ...); unused
/// for CSV. The container is left default: the caller sets it. InputError naming the file
/// (and the line) for anything else.
Packing read_packing_file(const std::filesystem::path& path,
                          const std::vector<std::string>& dump_type_names = {});

/// Writes `packing` in the format of the path's extension (see packing_format_for_path),
/// through a temporary file and a rename.
void write_packing_file(const std::filesystem::path& path, const Packing& packing);

/// Text scanning shared by the packing readers of io/ (not meant for other modules): the file
/// is read whole, split into lines without copies, and every error names the file and line.
namespace packing_text {

/// A whole text file in memory, read line by line.
class TextFile {
 public:
  /// Reads `path`. InputError naming it when it cannot be read, is a folder, holds a control
  /// byte other than tab/CR/LF (a binary file; the message gives the line), or ends in a line
  /// that has no newline, which is how a truncated write looks.
  explicit TextFile(const std::filesystem::path& path);

  /// The path as messages quote it.
  const std::string& name() const { return m_name; }
  /// The next line, without its newline and a trailing CR; false at the end of the file.
  bool next_line(std::string_view& line);
  /// Number of the line last returned by next_line, from 1 (0 before the first).
  std::int64_t line_number() const { return m_line; }
  /// Bytes not yet returned.
  std::size_t remaining() const { return m_text.size() - m_offset; }

  /// Where reading stands, to come back to with seek().
  struct Position {
    std::size_t offset = 0;
    std::int64_t line = 0;
  };
  Position position() const { return {m_offset, m_line}; }
  void seek(Position position) {
    m_offset = position.offset;
    m_line = position.line;
  }

  /// Throws InputError "'FILE' line N: what" for the line last read.
  [[noreturn]] void fail(std::string_view what) const;
  /// Throws InputError "'FILE' line N: what".
  [[noreturn]] void fail_at(std::int64_t line, std::string_view what) const;
  /// Throws InputError "'FILE': what".
  [[noreturn]] void fail_file(std::string_view what) const;

 private:
  std::string m_name;
  std::string m_text;
  std::size_t m_offset = 0;
  std::int64_t m_line = 0;
};

/// The whole token as a finite double (std::from_chars, one leading '+' allowed); nothing for
/// trailing characters, nan, inf or out-of-range values.
std::optional<double> parse_finite(std::string_view token);
/// The whole token as a decimal integer (one leading '+' allowed).
std::optional<std::int64_t> parse_integer(std::string_view token);
/// Without leading and trailing blanks (space, tab, CR).
std::string_view trim(std::string_view text);
/// Only blanks.
bool is_blank(std::string_view text);
/// Splits at runs of spaces/tabs into `fields` (cleared first).
void split_whitespace(std::string_view line, std::vector<std::string_view>& fields);
/// `token` in single quotes for a message: shortened past 40 characters, bytes outside
/// printable ASCII shown as \xNN.
std::string quote_token(std::string_view token);
/// Appends `value` in shortest round-trip form (std::to_chars): parsing it gives the same bits.
void append_number(std::string& out, double value);
/// Appends a decimal integer.
void append_integer(std::string& out, std::int64_t value);

/// Throws InputError naming the line of a duplicated id (and of its first use), if any:
/// `lines[i]` is the line of `ids[i]`.
void check_unique_ids(const TextFile& file, const std::vector<std::int64_t>& ids,
                      const std::vector<std::int64_t>& lines);

}  // namespace packing_text
}  // namespace beadpack
