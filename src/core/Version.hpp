// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>

namespace beadpack {

/// The release version, e.g. "0.1.0".
std::string_view version();
/// The git revision the binary was built from ("abc123def456", "-dirty" when uncommitted).
std::string_view git_revision();

}  // namespace beadpack
