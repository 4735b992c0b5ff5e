#include "app/sweep_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>

#include "app/common.hpp"
#include "app/sweep_case_files.hpp"
#include "app/sweep_interrupt.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace heavesim::app {

CaseRunner processRunner(const fs::path& self, const std::vector<std::string>& extra) {
  return [self, extra](const fs::path& dir) -> CaseResult {
    std::vector<std::string> args{self.string(), "run", (dir / "scenario.yaml").string(), "--out", dir.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    const std::string log = (dir / "run.log").string();
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    pid_t pid = 0;
    // the child dies with the sweep (SIGKILL included): HEAVESIM_SWEEP_PARENT makes it set
    // PR_SET_PDEATHSIG (main.cpp), so no orphan writes into a case that a resumed sweep reruns
    std::vector<std::string> env_strings{"HEAVESIM_SWEEP_PARENT=" + std::to_string(getpid())};
    for (char** e = environ; *e; ++e)
      if (std::string(*e).rfind("HEAVESIM_SWEEP_PARENT=", 0) != 0) env_strings.emplace_back(*e);
    std::vector<char*> envp;
    for (auto& e : env_strings) envp.push_back(e.data());
    envp.push_back(nullptr);
    const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&fa);
    CaseResult r;
    if (rc != 0) {
      r.status = CaseResult::Status::Failed;
      r.error = "cannot start " + self.string();
      return r;
    }
    registerChildProcess(pid);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    unregisterChildProcess(pid);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    auto lastLine = [&]() {
      std::ifstream in(log);
      std::string line, last;
      while (std::getline(in, line))
        if (!trimBlanks(line).empty()) last = line;
      return last;
    };
    if (fs::exists(dir / "summary.json")) {
      r.summary = readJson(dir / "summary.json");
      const bool failed = code != 0 || (r.summary.is_object() && r.summary.contains("error"));
      r.status = failed ? CaseResult::Status::Failed : CaseResult::Status::Ok;
      if (failed) r.error = r.summary.is_object() && r.summary.contains("error") ? jsonScalar(r.summary["error"]) : lastLine();
      return r;
    }
    r.status = code == kBadInput ? CaseResult::Status::BadInput : CaseResult::Status::Failed;
    r.error = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status)) : lastLine();
    if (r.status == CaseResult::Status::Failed && !sweepInterrupted()) writeTextAtomic(dir / "error.txt", r.error + "\n");
    return r;
  };
}

}  // namespace heavesim::app
