// SIGINT and SIGTERM for the pera command, the one place that handles them: the first one sets
// the stop flag that a run, a video or a sweep reads (it stops at its next tick, frame or run
// and keeps what it has); SA_RESETHAND gives a second one the default effect (ends pera at
// once), for a user who does not want to wait. The libraries have no global: the command owns
// the flag and passes it in.
#pragma once

#include <atomic>
#include <csignal>

namespace pera::cli {

/// Set by the first SIGINT or SIGTERM: a lock-free atomic, so that storing it is
/// async-signal-safe.
extern std::atomic<bool> g_stop;
/// The signal that set it; 0: none.
extern volatile std::sig_atomic_t g_signal;

/// Installs the handler for SIGINT and SIGTERM (SA_RESTART | SA_RESETHAND).
void install_stop_handlers();

/// "SIGINT" or "SIGTERM".
const char* signal_name(int sig);

}  // namespace pera::cli
