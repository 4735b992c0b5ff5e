#include "app/sweep_interrupt.hpp"

#include <atomic>
#include <csignal>
#include <mutex>
#include <set>

namespace heavesim::app {

namespace {

std::atomic<bool> g_interrupted{false};
std::mutex g_children_mutex;
std::set<pid_t> g_children;

void onSignal(int) { g_interrupted = true; }

}  // namespace

void installInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}
bool sweepInterrupted() { return g_interrupted; }

void registerChildProcess(pid_t pid) {
  std::lock_guard<std::mutex> lock(g_children_mutex);
  g_children.insert(pid);
}

void unregisterChildProcess(pid_t pid) {
  std::lock_guard<std::mutex> lock(g_children_mutex);
  g_children.erase(pid);
}

void terminateChildProcesses() {
  std::lock_guard<std::mutex> lock(g_children_mutex);
  for (pid_t pid : g_children) kill(pid, SIGTERM);
}

}  // namespace heavesim::app
