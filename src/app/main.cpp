// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include <exception>
#include <iostream>
#include <string>

#include "app/Commands.hpp"
#include "app/ExitCodes.hpp"
#include "app/Mpi.hpp"
#include "core/Interrupt.hpp"
#include "core/Version.hpp"

namespace {

int run(int argc, char** argv) {
  using namespace beadpack;
  CLI::App cli{
      "beadpack: packs spheres three ways (dem, deposition, ls) on one scene and "
      "measures every packing with one analysis."};
  cli.name("beadpack");
  cli.require_subcommand(0, 1);
  cli.set_version_flag("--version", std::string("beadpack ") + std::string(version()) +
                                        " (revision " + std::string(git_revision()) + ")");
  app::Action chosen;
  app::add_run_command(cli, chosen);
  app::add_analyze_command(cli, chosen);
  app::add_section_command(cli, chosen);
  app::add_compare_command(cli, chosen);
  app::add_sweep_command(cli, chosen);
  app::add_merge_command(cli, chosen);
  app::add_export_command(cli, chosen);
  app::add_regress_command(cli, chosen);
  app::add_bench_command(cli, chosen);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    // Bad flags are bad input: exit 2, whatever CLI11's own code would be, in the same form
    // as every other error.
    std::cerr << "beadpack: error: " << e.what() << " (see beadpack --help)\n";
    return 2;
  }
  if (!chosen) {
    std::cout << cli.help();
    return 0;
  }
  return app::exit_code_of(chosen);
}

}  // namespace

// Building the command line can fail too (out of memory): no exception leaves main.
int main(int argc, char** argv) {
  beadpack::app::mpi_start(argc, argv);  // a no-op unless built with MPI and started by mpirun
  beadpack::install_interrupt_handlers();
  try {
    const int code = run(argc, argv);
    beadpack::app::mpi_stop();
    return code;
  } catch (const std::exception& e) {
    std::cerr << "beadpack: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "beadpack: internal error\n";
  }
  return 1;
}
