// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
//
// toml++ and nlohmann-json side by side (scene/ only): TOML text from a node, a node's JSON
// and JSON back to TOML tables, each done by the libraries rather than by hand.
#pragma once

#include <toml++/toml.h>

#include <nlohmann/json.hpp>
#include <string>

namespace beadpack {

/// `node` as TOML text: a table as a document, a value (an inline table among them) as the
/// right-hand side of `key = value`. Strings are basic strings, control characters escaped.
///
/// Doubles are written exactly but not always in their shortest form: the toml++ this
/// project links (Debian's 3.3 shared library) is built without floating-point to_chars and
/// prints max_digits10 = 17 significant digits (0.1 as 0.10000000000000001), which reads
/// back to the same double. JSON (json_of) gives the shortest form.
std::string toml_text(const toml::node& node);

/// The JSON of a TOML node: tables as objects, arrays as arrays, numbers, strings and
/// booleans as themselves. Throws std::logic_error on a date or time (scenes hold none).
nlohmann::json json_of(const toml::node& node);

/// The TOML table of a JSON object, in one step: objects as tables, integers as integers,
/// other numbers as floats. InputError, naming `origin`, on a null or an integer TOML cannot
/// hold.
toml::table table_of(const nlohmann::json& object, const std::string& origin);

}  // namespace beadpack
