// Interrupting a sweep: SIGINT / SIGTERM set a flag that the runner polls (no new cases are
// launched), and the child processes of running cases, registered here, get SIGTERM once.
#pragma once

#include <sys/types.h>

namespace heavesim::app {

/// Installs SIGINT/SIGTERM handlers that set the flag sweepInterrupted() reads.
void installInterruptHandlers();
bool sweepInterrupted();

/// The child processes of running cases (registered by the process runner while they run).
void registerChildProcess(pid_t pid);
void unregisterChildProcess(pid_t pid);
/// Sends SIGTERM to every registered child process.
void terminateChildProcesses();

}  // namespace heavesim::app
