// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "scene/TomlConvert.hpp"

#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

#include "core/Errors.hpp"

namespace beadpack {

namespace {

// Basic strings only (a literal or multi-line string cannot hold every character, and a
// `--set` value reads better in one form); no indentation, as scene files are written.
constexpr toml::format_flags text_flags = toml::format_flags::allow_unicode_strings;

using TomlValue = std::variant<toml::table, toml::array, std::string, bool, std::int64_t, double>;

// The TOML value of `v` (a variant, not a callback: a template recursing through lambdas
// would instantiate without end).
TomlValue toml_value(const nlohmann::json& v, const std::string& origin) {
  using Type = nlohmann::json::value_t;
  switch (v.type()) {
    case Type::object:
      return table_of(v, origin);
    case Type::array: {
      toml::array array;
      for (const auto& element : v)
        std::visit([&](auto&& x) { array.push_back(std::forward<decltype(x)>(x)); },
                   toml_value(element, origin));
      return array;
    }
    case Type::string:
      return v.get<std::string>();
    case Type::boolean:
      return v.get<bool>();
    case Type::number_integer:
      return v.get<std::int64_t>();
    case Type::number_unsigned:
      if (v.get<std::uint64_t>() >
          static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        break;
      return v.get<std::int64_t>();
    case Type::number_float:
      return v.get<double>();
    default:
      break;
  }
  throw InputError(origin + ": the scene holds a value a scene file cannot (" + v.dump() + ")");
}

}  // namespace

std::string toml_text(const toml::node& node) {
  std::ostringstream out;
  out << toml::toml_formatter{node, text_flags};
  return out.str();
}

nlohmann::json json_of(const toml::node& node) {
  if (const auto* t = node.as_table()) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& [key, value] : *t) object[std::string(key.str())] = json_of(value);
    return object;
  }
  if (const auto* a = node.as_array()) {
    nlohmann::json array = nlohmann::json::array();
    for (const auto& value : *a) array.push_back(json_of(value));
    return array;
  }
  if (const auto* v = node.as_string()) return v->get();
  if (const auto* v = node.as_integer()) return v->get();
  if (const auto* v = node.as_floating_point()) return v->get();
  if (const auto* v = node.as_boolean()) return v->get();
  throw std::logic_error("json_of: a date or time, which no scene holds");
}

toml::table table_of(const nlohmann::json& object, const std::string& origin) {
  if (!object.is_object())
    throw InputError(origin + ": expected an object, found " + object.dump());
  toml::table table;
  for (const auto& item : object.items()) {
    const std::string& key = item.key();
    std::visit([&](auto&& x) { table.insert(key, std::forward<decltype(x)>(x)); },
               toml_value(item.value(), origin));
  }
  return table;
}

}  // namespace beadpack
