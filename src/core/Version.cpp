// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "core/Version.hpp"

namespace beadpack {

std::string_view version() { return BEADPACK_VERSION; }
std::string_view git_revision() { return BEADPACK_GIT_REVISION; }

}  // namespace beadpack
