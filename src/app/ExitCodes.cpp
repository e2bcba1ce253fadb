// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "app/ExitCodes.hpp"

#include <exception>
#include <iostream>
#include <new>

#include "core/Errors.hpp"
#include "core/Interrupt.hpp"

namespace beadpack::app {

int exit_code_of(const std::function<int()>& command) {
  try {
    return command();
  } catch (const InputError& e) {
    std::cerr << "beadpack: error: " << e.what() << "\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "beadpack: " << e.what() << "\n";
    return 1;
  } catch (const Interrupted&) {
    // The last OutputGuard normally ends the process first (core/Interrupt.hpp).
    exit_interrupted();
  } catch (const RunError& e) {
    std::cerr << "beadpack: run failed: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "beadpack: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "beadpack: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace beadpack::app
