// Copyright (c) 2026 the beadpack authors
// SPDX-License-Identifier: MIT
#include "app/RunCheckpoints.hpp"

#include <utility>

#include "core/Interrupt.hpp"
#include "io/AtomicFile.hpp"

namespace beadpack::app {

RunCheckpoints::RunCheckpoints(std::filesystem::path dir, Checkpoint identity, double every_s,
                               std::string resume)
    : m_dir(std::move(dir)), m_identity(std::move(identity)), m_resume(std::move(resume)) {
  if (m_resume.empty()) m_resume = resume_command(m_dir);
  if (every_s > 0.0) {
    m_every = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(every_s));
    m_next = Clock::now() + m_every;
  }
}

bool RunCheckpoints::due() {
  if (interrupt_signal() != 0) return true;
  return m_every > Clock::duration::zero() && Clock::now() >= m_next;
}

void RunCheckpoints::save(std::string state) {
  m_identity.state = std::move(state);
  ensure_directory(m_dir);
  write_checkpoint(path(), m_identity);
  m_identity.state = std::string();
  ++m_saved;
  if (m_every > Clock::duration::zero()) m_next = Clock::now() + m_every;
  if (interrupt_signal() != 0) {
    set_interrupt_message("beadpack: interrupted; checkpoint written to " + path().string() +
                          "; continue with: " + m_resume);
    throw Interrupted();
  }
  // A signal that comes after the packer's last look at it ends the run without a new one.
  set_interrupt_message("beadpack: interrupted; the last checkpoint is " + path().string() +
                        "; continue with: " + m_resume);
}

std::string resume_command(const std::filesystem::path& dir) {
  return "beadpack run --resume " + dir.string();
}

}  // namespace beadpack::app
