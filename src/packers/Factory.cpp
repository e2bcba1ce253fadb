// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "core/Errors.hpp"
#include "packers/Packer.hpp"
#include "packers/dem/Dem.hpp"
#include "packers/deposition/Deposition.hpp"
#include "packers/ls/Ls.hpp"

namespace beadpack {

std::string_view method_name(Method method) {
  switch (method) {
    case Method::Dem:
      return "dem";
    case Method::Deposition:
      return "deposition";
    case Method::Ls:
      return "ls";
  }
  return "?";
}

Method parse_method(std::string_view name) {
  for (Method m : {Method::Dem, Method::Deposition, Method::Ls}) {
    if (name == method_name(m)) return m;
  }
  throw InputError("unknown method '" + std::string(name) + "': allowed are dem, deposition, ls");
}

// An enum and a switch rather than a registry: every method is listed here once, and a new
// enum value does not compile (-Wswitch under -Werror) until it is dispatched.
RunResult run_method(Method method, const Scene& scene, std::uint64_t seed, Progress& progress,
                     const RunOptions& options) {
  switch (method) {
    case Method::Dem:
      return run_dem(scene, seed, progress);
    case Method::Deposition:
      return run_deposition(scene, seed, progress);
    case Method::Ls:
      return run_ls(scene, seed, progress, options.start);
  }
  throw InputError("unknown method");
}

}  // namespace beadpack
