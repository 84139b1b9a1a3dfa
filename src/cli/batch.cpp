// `tvplan batch DIR... [--jobs N]`: plans every scene under the folders, each in its own
// `tvplan plan` child process, so that one scene failing or crashing never stops the rest.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.h"
#include "io/io.h"

extern char** environ;

namespace tvplan::cli {
namespace fs = std::filesystem;

namespace {

struct BatchEntry {
  fs::path scene;
  std::string label;  ///< relative name, used for the output folder and the table
  fs::path out_dir;
  pid_t pid = -1;
  std::chrono::steady_clock::time_point started;
  double wall = 0;    ///< [s], of the child process
  int exit_code = -1; ///< -1 while running
  std::string outcome;
  nlohmann::json summary;
};

std::vector<BatchEntry> find_scenes(const BatchOptions& o) {
  std::vector<BatchEntry> entries;
  for (const auto& d : o.dirs) {
    fs::path root = fs::path(d).lexically_normal();
    std::vector<fs::path> found;
    for (const auto& e : fs::recursive_directory_iterator(root))
      if (e.is_regular_file() && e.path().extension() == ".xml") found.push_back(e.path());
    std::sort(found.begin(), found.end());
    for (const auto& p : found) {
      BatchEntry b;
      b.scene = p;
      fs::path rel = p.lexically_relative(root).replace_extension();
      if (o.dirs.size() > 1) rel = root.filename() / rel;
      b.label = rel.generic_string();
      b.out_dir = fs::path(o.out_dir) / rel;
      entries.push_back(std::move(b));
    }
  }
  return entries;
}

void start(BatchEntry& b, const BatchOptions& o) {
  make_output_folder(b.out_dir.string());
  std::vector<std::string> args = {o.self, "plan", b.scene.string(), "-o", b.out_dir.string(), "--quiet"};
  // Share the machine's threads among the scenes planned at once, unless the user chose.
  if (std::none_of(o.plan_args.begin(), o.plan_args.end(),
                   [](const std::string& a) { return a.rfind("--threads", 0) == 0; })) {
    args.push_back("--threads");
    args.push_back(std::to_string(std::max(1, default_threads() / std::max(1, o.jobs))));
  }
  args.insert(args.end(), o.plan_args.begin(), o.plan_args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  std::string log = (b.out_dir / "log.txt").string();
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  b.started = std::chrono::steady_clock::now();
  if (posix_spawn(&b.pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
    b.pid = -1;
    b.exit_code = 127;
  }
  posix_spawn_file_actions_destroy(&actions);
}

void finish(BatchEntry& b, int status) {
  b.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - b.started).count();
  if (WIFEXITED(status)) {
    b.exit_code = WEXITSTATUS(status);
  } else {
    b.exit_code = 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  }
  fs::path summary = b.out_dir / (b.scene.stem().string() + ".summary.json");
  std::error_code ec;
  if (!fs::exists(summary, ec) && fs::is_directory(b.out_dir, ec))  // a scene with several tasks: <scene>.<task>.summary.json
    for (const fs::directory_entry& e : fs::directory_iterator(b.out_dir, ec)) {
      const std::string f = e.path().filename().string();
      if (f.size() > 13 && f.compare(f.size() - 13, 13, ".summary.json") == 0) summary = e.path();
    }
  if (b.exit_code <= 1 && fs::exists(summary)) {
    try {
      std::ifstream in(summary);
      b.summary = nlohmann::json::parse(in);
    } catch (const std::exception&) {
      b.summary = nullptr;
    }
  }
  if (WIFSIGNALED(status)) b.outcome = "crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  else if (b.exit_code == 0) b.outcome = "solved";
  else if (b.exit_code == 1) b.outcome = b.summary.is_object() ? b.summary.value("status", std::string("not solved")) : "not solved";
  else if (b.exit_code == 2) b.outcome = "bad input";
  else b.outcome = "failed (exit " + std::to_string(b.exit_code) + ")";
}

std::string first_error_line(const BatchEntry& b) {
  std::ifstream in(b.out_dir / "log.txt");
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string number(const nlohmann::json& j, const char* key, int digits) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return "";
  std::ostringstream s;
  s << std::setprecision(digits) << j[key].get<double>();
  return s.str();
}
std::string rating(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains("ratings")) return "";
  return number(j["ratings"], key, 6);
}

void write_tables(const std::vector<BatchEntry>& entries, const BatchOptions& o) {
  fs::path csv = fs::path(o.out_dir) / "batch-summary.csv";
  fs::path md = fs::path(o.out_dir) / "batch-summary.md";
  write_file_atomically(csv.string(), [&](std::ostream& out) {
    out << "scene,status,exit,wall_time_s,base_points,collision_rating,torque_rating,note\n";
    for (const auto& b : entries) {
      std::string note = b.exit_code >= 2 ? first_error_line(b) : "";
      std::replace(note.begin(), note.end(), '"', '\'');
      out << b.label << "," << b.outcome << "," << b.exit_code << "," << std::setprecision(4) << b.wall << ","
          << number(b.summary, "base_points", 10) << "," << rating(b.summary, "collision") << ","
          << rating(b.summary, "torque") << ",\"" << note << "\"\n";
    }
  });
  write_file_atomically(md.string(), [&](std::ostream& out) {
    out << "| scene | status | wall time [s] | base points | collision rating | torque rating |\n"
        << "|---|---|---:|---:|---:|---:|\n";
    for (const auto& b : entries)
      out << "| " << b.label << " | " << b.outcome << " | " << std::fixed << std::setprecision(2) << b.wall
          << std::defaultfloat << " | " << number(b.summary, "base_points", 10) << " | "
          << rating(b.summary, "collision") << " | " << rating(b.summary, "torque") << " |\n";
  });
  std::cerr << "tvplan batch: wrote " << csv.string() << " and " << md.string() << "\n";
}

}  // namespace

int run_batch(const BatchOptions& o) {
  std::vector<BatchEntry> entries = find_scenes(o);
  if (entries.empty()) throw InputError("batch: no *.xml scenes found under the given folders");
  // Run the child from this very executable, even when invoked through PATH.
  BatchOptions opts = o;
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) opts.self = self.string();
  make_output_folder(opts.out_dir);

  size_t next = 0, done = 0;
  std::map<pid_t, size_t> running;
  while (done < entries.size()) {
    while (running.size() < static_cast<size_t>(std::max(1, opts.jobs)) && next < entries.size()) {
      start(entries[next], opts);
      if (entries[next].pid > 0) running[entries[next].pid] = next;
      else {
        entries[next].outcome = "failed to start";
        ++done;
      }
      ++next;
    }
    if (running.empty()) continue;
    int status = 0;
    pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    BatchEntry& b = entries[it->second];
    running.erase(it);
    finish(b, status);
    ++done;
    std::cerr << "[" << done << "/" << entries.size() << "] " << b.label << ": " << b.outcome << " (" << std::fixed
              << std::setprecision(2) << b.wall << " s)" << std::defaultfloat;
    if (b.exit_code >= 2) std::cerr << " — " << first_error_line(b);
    std::cerr << "\n";
  }
  write_tables(entries, opts);
  bool all_solved = std::all_of(entries.begin(), entries.end(), [](const BatchEntry& b) { return b.exit_code == 0; });
  size_t solved = std::count_if(entries.begin(), entries.end(), [](const BatchEntry& b) { return b.exit_code == 0; });
  std::cerr << "tvplan batch: " << solved << " of " << entries.size() << " scenes solved\n";
  return all_solved ? kExitOk : kExitNotSolved;
}

}  // namespace tvplan::cli
