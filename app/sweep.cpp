#include "app/sweep.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "app/common.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace heavesim::app {

namespace {

std::atomic<bool> g_interrupted{false};
std::mutex g_children_mutex;
std::set<pid_t> g_children;

void onSignal(int) { g_interrupted = true; }

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

double parseNumber(const std::string& token, const std::string& option) {
  size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(token, &used);
  } catch (...) {
    used = 0;
  }
  if (used != token.size() || !std::isfinite(x))
    throw UsageError(option + ": expected a number, got '" + token + "'");
  return x;
}

std::string formatValue(double x) {
  std::ostringstream o;
  o << std::setprecision(12) << x;
  return o.str();
}

std::string caseName(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "case_%05d", index);
  return buf;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += (c == '\n' ? ' ' : c);
  }
  return q + "\"";
}

std::vector<std::string> csvSplit(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cur += '"', ++i;
      else if (c == '"') quoted = false;
      else cur += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::string jsonScalar(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) {
    std::ostringstream o;
    o << std::setprecision(17) << v.get<double>();
    return o.str();
  }
  return v.dump();
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in, nullptr, false);
}

void writeTextAtomic(const fs::path& p, const std::string& text) {
  AtomicFile f(p);
  f.stream() << text;
  f.commit();
}

/// The columns of sweep.csv after the parameters: preferred summary figures first.
const char* kPreferred[] = {"efficiency", "platform_heave_amplitude_m", "crown_block_heave_amplitude_m",
                            "stroke_range_m", "min_gas_pressure_pa", "max_gas_pressure_pa", "integrator",
                            "steps", "rhs_evaluations", "wall_time_s"};

nlohmann::json definitionOf(const SweepOptions& o) {
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : o.params) params.push_back({{"path", p.path}, {"values", p.values}});
  nlohmann::json sets = nlohmann::json::array();
  for (const auto& s : o.sets) sets.push_back({s.first, s.second});
  return {{"scenario", o.scenario.empty() ? "<built-in default>" : o.scenario.string()},
          {"scenario_hash", std::to_string(std::hash<std::string>{}(o.scenario_text))},
          {"params", params},
          {"set", sets}};
}

}  // namespace

void installInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}
bool sweepInterrupted() { return g_interrupted; }

SweepParam parseSweepParam(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UsageError("--param: expected PATH=START:STOP:STEP or PATH=V1,V2,..., got '" + text + "'");
  SweepParam p;
  p.path = trim(text.substr(0, eq));
  const std::string rhs = text.substr(eq + 1);
  const std::string opt = "--param " + p.path;
  if (rhs.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream ss(rhs);
    for (std::string t; std::getline(ss, t, ':');) parts.push_back(trim(t));
    if (parts.size() != 3) throw UsageError(opt + ": expected START:STOP:STEP, got '" + rhs + "'");
    const double a = parseNumber(parts[0], opt), b = parseNumber(parts[1], opt), h = parseNumber(parts[2], opt);
    if (!(h > 0.0) || b < a) throw UsageError(opt + ": expected START <= STOP and STEP > 0, got '" + rhs + "'");
    const long n = std::lround(std::floor((b - a) / h + 1e-9));
    if (n > 100000) throw UsageError(opt + ": more than 100000 values");
    for (long k = 0; k <= n; ++k) p.values.push_back(formatValue(a + static_cast<double>(k) * h));
  } else {
    std::stringstream ss(rhs);
    for (std::string t; std::getline(ss, t, ',');) {
      t = trim(t);
      if (t.empty()) throw UsageError(opt + ": empty value in '" + rhs + "'");
      p.values.push_back(t);
    }
  }
  if (p.values.empty()) throw UsageError(opt + ": no values");
  return p;
}

std::pair<int, int> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  int k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    size_t u1 = 0, u2 = 0;
    k = std::stoi(text.substr(0, slash), &u1);
    n = std::stoi(text.substr(slash + 1), &u2);
    if (u1 != slash || u2 != text.size() - slash - 1) throw std::invalid_argument("");
  } catch (...) {
    throw UsageError("--shard: expected K/N (e.g. 2/8), got '" + text + "'");
  }
  if (n < 1 || k < 1 || k > n) throw UsageError("--shard: expected 1 <= K <= N, got '" + text + "'");
  return {k, n};
}

std::vector<SweepCase> sweepGrid(const std::vector<SweepParam>& params) {
  size_t total = 1;
  for (const auto& p : params) total *= p.values.size();
  std::vector<SweepCase> cases(total);
  for (size_t c = 0; c < total; ++c) {
    cases[c].index = static_cast<int>(c);
    size_t rem = c;
    std::vector<std::pair<std::string, std::string>> vals(params.size());
    for (size_t k = params.size(); k-- > 0;) {
      const size_t n = params[k].values.size();
      vals[k] = {params[k].path, params[k].values[rem % n]};
      rem /= n;
    }
    cases[c].values = std::move(vals);
  }
  return cases;
}

void applyOverride(YAML::Node& root, const std::string& path, const std::string& value) {
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw UsageError("override '" + path + "': empty key in the path");
    keys.push_back(k);
  }
  if (keys.empty()) throw UsageError("override: empty path");
  if (!root.IsMap()) root = YAML::Node(YAML::NodeType::Map);
  YAML::Node cur = root;
  std::string done;
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    done += (done.empty() ? "" : ".") + keys[i];
    YAML::Node next = cur[keys[i]];
    if (!next.IsDefined() || next.IsNull()) {
      cur[keys[i]] = YAML::Node(YAML::NodeType::Map);
      next = cur[keys[i]];
    } else if (!next.IsMap()) {
      throw UsageError("override '" + path + "': '" + done + "' is not a map");
    }
    cur.reset(next);  // rebind (plain assignment would overwrite the node's value)
  }
  YAML::Node v;
  try {
    v = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw UsageError("override '" + path + "=" + value + "': not a YAML value (" + e.msg + ")");
  }
  cur[keys.back()] = v;
}

void writeSweepCsv(const fs::path& dir, const std::vector<SweepParam>& params) {
  struct Row {
    int index;
    std::string status;
    std::map<std::string, std::string> values;
    nlohmann::json summary;
  };
  std::vector<Row> rows;
  std::set<std::string> keys;
  const fs::path cases = dir / "cases";
  if (fs::exists(cases)) {
    for (const auto& e : fs::directory_iterator(cases)) {
      if (!e.is_directory()) continue;
      const nlohmann::json meta = readJson(e.path() / "case.json");
      if (!meta.is_object()) continue;
      Row r;
      r.index = meta.value("index", -1);
      for (const auto& [k, v] : meta["values"].items()) r.values[k] = v.get<std::string>();
      if (fs::exists(e.path() / "summary.json")) {
        r.summary = readJson(e.path() / "summary.json");
        r.status = r.summary.is_object() && r.summary.contains("error") ? "failed" : "ok";
      } else if (fs::exists(e.path() / "error.txt")) {
        std::ifstream in(e.path() / "error.txt");
        std::string msg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        r.status = "failed";
        r.summary = {{"error", trim(msg)}};
      } else {
        continue;  // not finished
      }
      if (r.summary.is_object())
        for (const auto& [k, v] : r.summary.items())
          if (!v.is_structured()) keys.insert(k);
      rows.push_back(std::move(r));
    }
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.index < b.index; });
  std::vector<std::string> cols;
  for (const char* k : kPreferred)
    if (keys.erase(k)) cols.push_back(k);
  const bool has_error = keys.erase("error") > 0;
  for (const auto& k : keys) cols.push_back(k);
  if (has_error) cols.push_back("error");
  std::ostringstream out;
  out << "case,status";
  for (const auto& p : params) out << "," << csvField(p.path);
  for (const auto& c : cols) out << "," << csvField(c);
  out << "\n";
  for (const Row& r : rows) {
    out << r.index << "," << r.status;
    for (const auto& p : params) out << "," << csvField(r.values.count(p.path) ? r.values.at(p.path) : "");
    for (const auto& c : cols)
      out << "," << (r.summary.is_object() && r.summary.contains(c) ? csvField(jsonScalar(r.summary[c])) : "");
    out << "\n";
  }
  writeTextAtomic(dir / "sweep.csv", out.str());
}

SweepOutcome runSweep(const SweepOptions& o, const CaseRunner& runner) {
  makeOutputDirectory(o.out);
  const nlohmann::json def = definitionOf(o);
  const fs::path def_path = o.out / "sweep.json";
  if (fs::exists(def_path)) {
    const nlohmann::json old = readJson(def_path);
    if (!old.is_object() || old.value("definition", nlohmann::json()) != def)
      throw UsageError("--out: " + o.out.string() +
                       " holds a different sweep (sweep.json differs): choose another directory");
  } else {
    writeTextAtomic(def_path, nlohmann::json({{"definition", def}}).dump(2) + "\n");
  }
  const YAML::Node base = o.scenario_text.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::Load(o.scenario_text);
  std::vector<SweepCase> pending;
  SweepOutcome outcome;
  for (const SweepCase& c : sweepGrid(o.params)) {
    if (c.index % o.shards != o.shard - 1) continue;
    ++outcome.total;
    const fs::path dir = o.out / "cases" / caseName(c.index);
    if (fs::exists(dir / "summary.json")) {
      ++outcome.skipped;
      continue;
    }
    fs::create_directories(dir);
    fs::remove(dir / "error.txt");
    YAML::Node scen = YAML::Clone(base);
    for (const auto& s : o.sets) applyOverride(scen, s.first, s.second);
    for (const auto& v : c.values) applyOverride(scen, v.first, v.second);
    YAML::Emitter em;
    em << scen;
    std::string header = "# heavesim sweep case " + std::to_string(c.index) + ":";
    nlohmann::json values = nlohmann::json::object();
    for (const auto& v : c.values) {
      header += " " + v.first + "=" + v.second;
      values[v.first] = v.second;
    }
    writeTextAtomic(dir / "scenario.yaml", header + "\n" + em.c_str() + "\n");
    writeTextAtomic(dir / "case.json", nlohmann::json({{"index", c.index}, {"values", values}}).dump(2) + "\n");
    pending.push_back(c);
  }
  writeSweepCsv(o.out, o.params);

  std::mutex mutex;
  std::atomic<size_t> next{0};
  int running = 0, done_now = 0;
  const auto start = std::chrono::steady_clock::now();
  auto report = [&](const std::string& line) {
    if (o.quiet) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int finished = outcome.skipped + done_now;
    const int left = outcome.total - finished;
    const double eta = done_now > 0 ? elapsed / done_now * left : 0.0;
    std::ostringstream s;
    s << finished << "/" << outcome.total << " done, " << running << " running, " << outcome.failed << " failed, ETA "
      << static_cast<long>(eta) << " s";
    if (o.progress_bar) {
      if (o.verbose && !line.empty()) std::cerr << "\r\033[K" << "sweep: " << line << "\n";
      const int width = 30, filled = outcome.total ? width * finished / outcome.total : width;
      std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << s.str()
                << "   " << std::flush;
    } else if (!line.empty()) {
      std::cerr << "sweep: " << line << " (" << s.str() << ")\n";
    }
  };
  std::atomic<bool> bad_input{false};
  std::string bad_input_message;
  auto worker = [&]() {
    for (;;) {
      if (g_interrupted || bad_input) return;
      const size_t k = next++;
      if (k >= pending.size()) return;
      const SweepCase& c = pending[k];
      const fs::path dir = o.out / "cases" / caseName(c.index);
      {
        std::lock_guard<std::mutex> lock(mutex);
        ++running;
        report(o.verbose ? caseName(c.index) + " started in " + dir.string() : std::string());
      }
      CaseResult r = runner(dir);
      std::lock_guard<std::mutex> lock(mutex);
      --running;
      if (g_interrupted && r.status != CaseResult::Status::Ok && !fs::exists(dir / "summary.json")) {
        fs::remove(dir / "error.txt");  // cut short by the interrupt: not a result, rerun next time
        continue;
      }
      ++done_now;
      ++outcome.ran;
      std::string label = caseName(c.index);
      for (const auto& v : c.values) label += " " + v.first + "=" + v.second;
      if (r.status == CaseResult::Status::BadInput) {
        bad_input = true;
        bad_input_message = r.error;
        ++outcome.failed;
      } else if (r.status == CaseResult::Status::Failed) {
        ++outcome.failed;
        report(label + " failed: " + r.error);
      } else {
        report(label + " ok");
      }
      writeSweepCsv(o.out, o.params);
    }
  };
  std::atomic<bool> all_done{false};
  std::thread watcher([&]() {  // forwards an interrupt to the running children, once
    bool sent = false;
    while (!all_done) {
      if (g_interrupted && !sent) {
        std::lock_guard<std::mutex> lock(g_children_mutex);
        for (pid_t pid : g_children) kill(pid, SIGTERM);
        sent = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, o.jobs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  all_done = true;
  watcher.join();
  if (o.progress_bar && !o.quiet) std::cerr << "\n";
  writeSweepCsv(o.out, o.params);
  outcome.interrupted = g_interrupted;
  if (bad_input) throw UsageError("a sweep case has bad input: " + bad_input_message);
  return outcome;
}

int mergeSweeps(const std::vector<fs::path>& dirs, const fs::path& out) {
  if (dirs.empty()) throw UsageError("sweep merge: no shard directories given");
  nlohmann::json def;
  std::vector<std::string> header;
  std::map<int, std::map<std::string, std::string>> rows;
  std::vector<std::string> columns;
  for (const fs::path& d : dirs) {
    const nlohmann::json j = readJson(d / "sweep.json");
    if (!j.is_object() || !j.contains("definition"))
      throw UsageError("sweep merge: " + (d / "sweep.json").string() + " is missing or not a sweep definition");
    if (def.is_null()) def = j["definition"];
    else if (def != j["definition"])
      throw UsageError("sweep merge: " + d.string() + " comes from a different sweep than " + dirs[0].string());
    std::ifstream in(d / "sweep.csv");
    if (!in) throw UsageError("sweep merge: cannot read " + (d / "sweep.csv").string());
    std::string line;
    std::getline(in, line);
    const auto cols = csvSplit(line);
    for (const auto& c : cols)
      if (std::find(columns.begin(), columns.end(), c) == columns.end()) columns.push_back(c);
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      const auto f = csvSplit(line);
      std::map<std::string, std::string> r;
      for (size_t k = 0; k < cols.size() && k < f.size(); ++k) r[cols[k]] = f[k];
      const int idx = std::stoi(f[0]);
      if (rows.count(idx) && rows[idx] != r)
        throw UsageError("sweep merge: case " + std::to_string(idx) + " differs between shards");
      rows[idx] = r;
    }
  }
  makeOutputDirectory(out);
  std::ostringstream s;
  for (size_t k = 0; k < columns.size(); ++k) s << (k ? "," : "") << csvField(columns[k]);
  s << "\n";
  for (const auto& [idx, r] : rows) {
    for (size_t k = 0; k < columns.size(); ++k) s << (k ? "," : "") << csvField(r.count(columns[k]) ? r.at(columns[k]) : "");
    s << "\n";
  }
  writeTextAtomic(out / "sweep.csv", s.str());
  writeTextAtomic(out / "sweep.json", nlohmann::json({{"definition", def}, {"merged_from", [&] {
                                                         std::vector<std::string> v;
                                                         for (const auto& d : dirs) v.push_back(d.string());
                                                         return v;
                                                       }()}}).dump(2) + "\n");
  return static_cast<int>(rows.size());
}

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
    const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    CaseResult r;
    if (rc != 0) {
      r.status = CaseResult::Status::Failed;
      r.error = "cannot start " + self.string();
      return r;
    }
    {
      std::lock_guard<std::mutex> lock(g_children_mutex);
      g_children.insert(pid);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    {
      std::lock_guard<std::mutex> lock(g_children_mutex);
      g_children.erase(pid);
    }
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    auto lastLine = [&]() {
      std::ifstream in(log);
      std::string line, last;
      while (std::getline(in, line))
        if (!trim(line).empty()) last = line;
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
    if (r.status == CaseResult::Status::Failed && !g_interrupted) writeTextAtomic(dir / "error.txt", r.error + "\n");
    return r;
  };
}

}  // namespace heavesim::app
