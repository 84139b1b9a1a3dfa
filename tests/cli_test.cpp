// End-to-end tests of the `tvplan` executable: exit statuses, outputs, determinism, batch.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>
#include "io/io.h"
#include "planner/planner.h"
#include "test_files.h"

namespace fs = std::filesystem;

namespace {

struct Exec {
  int status = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs tvplan with `args`; `env` (e.g. "NAME=value ") is put before the command.
Exec run(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + std::string(TVPLAN_BINARY) + " " + args + " 2>&1";
  Exec r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

/// User + system CPU seconds of every child process waited for so far (and their waited-for
/// children: `run`'s shell waits for tvplan).
double children_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  auto sec = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return sec(u.ru_utime) + sec(u.ru_stime);
}

std::string src(const std::string& rel) { return std::string(TVPLAN_SOURCE_DIR) + "/" + rel; }

/// A fresh output folder per test (tests run in parallel under ctest).
fs::path out_dir() { return tvplan::test::fresh_test_dir("tvplan-cli-test"); }

using tvplan::test::slurp;

}  // namespace

TEST(Cli, HelpAndUsage) {
  Exec h = run("--help");
  EXPECT_EQ(h.status, 0);
  for (const char* c : {"plan", "check", "rate", "verify", "render", "batch"}) EXPECT_NE(h.output.find(c), std::string::npos) << c;
  EXPECT_EQ(run("").status, 2) << "no sub-command is a usage error";
  EXPECT_EQ(run("plan --no-such-flag " + src("scenes/demo.xml")).status, 2);
  Exec missing = run("/no/such/scene.xml");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("/no/such/scene.xml"), std::string::npos) << missing.output;
}

TEST(Cli, CheckDemoIsValid) {
  Exec r = run("check " + src("scenes/demo.xml"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("robot 'arm': 2 degrees of freedom"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 moving"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("valid"), std::string::npos);
}

TEST(Cli, BadSceneGivesOneMessageExit2AndNoOutput) {
  fs::path d = out_dir();
  Exec r = run(src("tests/scenes/broken.xml") + " -o " + d.string());
  EXPECT_EQ(r.status, 2);
  // One line: file:line: problem.
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find("tests/scenes/broken.xml:"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(d)) << "no output file may appear for bad input";
}

TEST(Cli, PlansDemoAndVerifies) {
  fs::path d = out_dir();
  Exec r = run(src("scenes/demo.xml") + " -o " + d.string() + " --no-render");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"demo.csv", "demo.basepoints.csv", "demo.summary.json"}) EXPECT_TRUE(fs::exists(d / f)) << f;
  auto j = nlohmann::json::parse(slurp(d / "demo.summary.json"));
  EXPECT_EQ(j["status"], "solved");
  EXPECT_TRUE(j["verification"]["ok"].get<bool>());
  EXPECT_EQ(j["ratings"]["collision"].get<double>(), 0);
  // The CSV: header, then samples every 0.01 s over [0, 10] s inclusive.
  std::ifstream csv(d / "demo.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,shoulder.position,elbow.position,shoulder.velocity", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 1001);
  Exec v = run("verify " + src("scenes/demo.xml") + " " + (d / "demo.csv").string());
  EXPECT_EQ(v.status, 0) << v.output;
  EXPECT_NE(v.output.find("valid"), std::string::npos);
}

// Fails if summary.json loses timings_s or one of its phases, if a phase is negative, if the
// phases add up to more than the total, or if --timings prints nothing.
TEST(Cli, ReportsWhereTheProcessTimeWent) {
  fs::path d = out_dir();
  Exec r = run(src("scenes/demo.xml") + " -o " + d.string() + " --no-render --timings");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("timings [s]: read "), std::string::npos) << r.output;
  auto j = nlohmann::json::parse(slurp(d / "demo.summary.json"));
  ASSERT_TRUE(j.contains("timings_s")) << j.dump(2);
  const auto& t = j["timings_s"];
  double sum = 0;
  for (const char* phase : {"read", "setup", "plan", "verify", "write", "render"}) {
    ASSERT_TRUE(t.contains(phase)) << phase;
    EXPECT_GE(t[phase].get<double>(), 0) << phase;
    sum += t[phase].get<double>();
  }
  EXPECT_LE(sum, t["total"].get<double>() * (1 + 1e-9)) << t.dump();
  EXPECT_EQ(t["plan"].get<double>(), j["wall_time_s"].get<double>());
}

// `plan --optimise`: the run re-checks once, what it writes (issue 17 item 4, the plan's own
// re-check taken over by the optimisation): the summary is solved and verified, the
// optimisation's search has its own phase in timings_s, and `tvplan verify` passes the CSV.
// Bounded by the optimisation's "no improvement" stop on the demo (budget large), not a time.
TEST(Cli, OptimisedRunReChecksWhatItWrites) {
  fs::path d = out_dir();
  Exec r = run(src("scenes/demo.xml") + " -o " + d.string() + " --no-render --optimise length --optimise-budget 600 --timings");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(", optimise "), std::string::npos) << r.output;
  auto j = nlohmann::json::parse(slurp(d / "demo.summary.json"));
  EXPECT_TRUE(j["solved"].get<bool>()) << j.dump(2);
  EXPECT_TRUE(j["verification"]["ok"].get<bool>()) << j.dump(2);
  ASSERT_TRUE(j["timings_s"].contains("optimise"));
  EXPECT_GT(j["timings_s"]["optimise"].get<double>(), 0);
  EXPECT_GT(j["optimisation"]["accepted"].get<long long>(), 0) << j["optimisation"].dump(2);
  Exec v = run("verify " + src("scenes/demo.xml") + " " + (d / "demo.csv").string());
  EXPECT_EQ(v.status, 0) << v.output;
}

// tvplan opens libOSMesa only to draw (src/cli/osmesa_loader.cpp): fails if the executable
// loads it at start-up again, e.g. linked with -lOSMesa. LD_DEBUG=libs is glibc's loader trace.
TEST(Cli, LoadsOsmesaOnlyToDraw) {
  Exec r = run("--version", "LD_DEBUG=libs ");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("libc.so"), std::string::npos) << "no loader trace: " << r.output;
  EXPECT_EQ(r.output.find("libOSMesa"), std::string::npos) << r.output;
}

// The same for libassimp (src/cli/assimp_loader.cpp) and libcairo (cairo_loader.cpp): neither
// is loaded at start-up; a scene with a mesh file loads assimp, and a plan without pictures
// never loads cairo. Fails if the executable links either again, or if src/render calls a cairo
// function the loader does not forward (the linker then takes it from libcairo).
TEST(Cli, LoadsAssimpOnlyForMeshesAndCairoOnlyToDraw) {
  Exec v = run("--version", "LD_DEBUG=libs ");
  ASSERT_EQ(v.status, 0) << v.output;
  EXPECT_NE(v.output.find("libc.so"), std::string::npos) << "no loader trace: " << v.output;
  EXPECT_EQ(v.output.find("libassimp"), std::string::npos) << v.output;
  EXPECT_EQ(v.output.find("libcairo"), std::string::npos) << v.output;
  const fs::path out = out_dir();
  Exec p = run("plan " + src("scenes/examples/mesh_link.xml") + " --no-render -q -o " + out.string(), "LD_DEBUG=libs ");
  ASSERT_EQ(p.status, 0) << p.output;
  EXPECT_NE(p.output.find("libassimp"), std::string::npos) << "the mesh file was read without assimp? " << p.output;
  EXPECT_EQ(p.output.find("libcairo"), std::string::npos) << p.output;
  EXPECT_TRUE(fs::exists(out / "mesh_link.csv"));
}

TEST(Cli, SameSeedGivesByteIdenticalOutputs) {
  fs::path d = out_dir();
  // Twice, and once more on another number of threads: the trajectory must not depend on it.
  const std::pair<const char*, const char*> runs[] = {{"a", "1"}, {"b", "1"}, {"c", "3"}};
  for (const auto& [sub, threads] : runs) {
    Exec r = run(src("scenes/demo.xml") + " --seed 7 --no-render -q --threads " + threads + " -o " + (d / sub).string());
    ASSERT_EQ(r.status, 0) << r.output;
  }
  EXPECT_EQ(slurp(d / "a/demo.csv"), slurp(d / "b/demo.csv"));
  EXPECT_EQ(slurp(d / "a/demo.basepoints.csv"), slurp(d / "b/demo.basepoints.csv"));
  EXPECT_EQ(slurp(d / "a/demo.csv"), slurp(d / "c/demo.csv"));
  EXPECT_EQ(slurp(d / "a/demo.basepoints.csv"), slurp(d / "c/demo.basepoints.csv"));
  EXPECT_FALSE(slurp(d / "a/demo.csv").empty());
}

TEST(Cli, StraightDemoTrajectoryCollidesAndRateSaysSo) {
  Exec r = run("rate " + src("scenes/demo.xml"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("not free"), std::string::npos) << r.output;
}

TEST(Cli, TorqueOnlyCaseIsSolved) {
  fs::path d = out_dir();
  // The straight motion violates the torque limit only.
  Exec rate = run("rate " + src("tests/scenes/torque_only.xml"));
  EXPECT_EQ(rate.status, 1) << rate.output;
  EXPECT_NE(rate.output.find("collision 0,"), std::string::npos) << rate.output;
  Exec r = run(src("tests/scenes/torque_only.xml") + " --no-render -o " + d.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(run("verify " + src("tests/scenes/torque_only.xml") + " " + (d / "torque_only.csv").string()).status, 0);
}

TEST(Cli, BlockedGoalEndsNotSolvedWithExit1) {
  fs::path d = out_dir();
  Exec r = run(src("tests/scenes/blocked_goal.xml") + " --no-render -o " + d.string());
  EXPECT_EQ(r.status, 1) << r.output;
  auto j = nlohmann::json::parse(slurp(d / "blocked_goal.summary.json"));
  EXPECT_FALSE(j["solved"].get<bool>());
  EXPECT_TRUE(fs::exists(d / "blocked_goal.csv")) << "the best trajectory is still written";
  EXPECT_EQ(run("verify " + src("tests/scenes/blocked_goal.xml") + " " + (d / "blocked_goal.csv").string()).status, 1);
  // --restarts 0 --explore off: the dissertation's single search gives up without starting again.
  fs::path single = d / "single";
  Exec s = run(src("tests/scenes/blocked_goal.xml") + " --no-render -q --restarts 0 --explore off -o " + single.string());
  EXPECT_EQ(s.status, 1) << s.output;
  const auto js = nlohmann::json::parse(slurp(single / "blocked_goal.summary.json"));
  EXPECT_EQ(js["restarts"].get<int>(), 0);
  EXPECT_EQ(js["explorations"].get<int>(), 0);
  EXPECT_GT(j["restarts"].get<int>(), 0);  // the default did start again
  // and then explored (planner/explore.h) as often as allowed, never reaching the walled-off goal
  EXPECT_EQ(j["explorations"].get<int>(), tvplan::PlanOptions{}.max_explorations);
  EXPECT_EQ(j["explorations_found"].get<int>(), 0);
}

TEST(Cli, VerifyFindsTamperedTrajectory) {
  fs::path d = out_dir();
  ASSERT_EQ(run(src("scenes/demo.xml") + " --no-render -q -o " + d.string()).status, 0);
  // Push the shoulder of one mid-trajectory row by 0.5 rad: a jump the verifier must report.
  std::ifstream in(d / "demo.csv");
  std::ofstream out(d / "tampered.csv");
  int row = 0;
  for (std::string line; std::getline(in, line); ++row) {
    if (row == 500) {
      auto c1 = line.find(','), c2 = line.find(',', c1 + 1);
      double q = std::stod(line.substr(c1 + 1, c2 - c1 - 1)) + 0.5;
      std::ostringstream s;
      s.precision(17);
      s << line.substr(0, c1 + 1) << q << line.substr(c2);
      line = s.str();
    }
    out << line << "\n";
  }
  out.close();
  Exec v = run("verify " + src("scenes/demo.xml") + " " + (d / "tampered.csv").string());
  EXPECT_EQ(v.status, 1) << v.output;
  EXPECT_NE(v.output.find("continuity"), std::string::npos) << v.output;
}

TEST(Cli, BatchFinishesOtherScenesAndReportsBrokenOne) {
  fs::path d = out_dir();
  fs::path scenes = d / "scenes";
  fs::create_directories(scenes);
  fs::copy_file(src("tests/scenes/torque_only.xml"), scenes / "torque_only.xml");
  fs::copy_file(src("tests/scenes/broken.xml"), scenes / "broken.xml");
  fs::copy_file(src("tests/scenes/blocked_goal.xml"), scenes / "blocked_goal.xml");
  Exec r = run("batch " + scenes.string() + " -j 2 -o " + (d / "out").string() + " --plan-args --no-render");
  EXPECT_EQ(r.status, 1) << r.output;  // not every scene solved
  std::string table = slurp(d / "out/batch-summary.csv");
  EXPECT_NE(table.find("torque_only,solved,0"), std::string::npos) << table;
  EXPECT_NE(table.find("broken,bad input,2"), std::string::npos) << table;
  EXPECT_NE(table.find("blocked_goal,not solved,1"), std::string::npos) << table;
  EXPECT_TRUE(fs::exists(d / "out/batch-summary.md"));
  EXPECT_TRUE(fs::exists(d / "out/torque_only/torque_only.csv"));
}

TEST(Cli, UnwritableOutputFolderIsBadInput) {
  // /proc does not allow new folders: one message naming the folder, exit 2, no crash.
  Exec r = run(src("scenes/demo.xml") + " --no-render -q -o /proc/tvplan-cannot-be-here");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("/proc/tvplan-cannot-be-here: cannot create the output folder"), std::string::npos) << r.output;
  // A file where the folder should be: refused before planning (one line, no result line).
  const fs::path d = out_dir();
  std::ofstream(d / "a-file") << "not a folder\n";
  Exec f = run(src("scenes/demo.xml") + " --no-render -q -o " + (d / "a-file").string());
  EXPECT_EQ(f.status, 2) << f.output;
  EXPECT_NE(f.output.find("a-file: cannot create the output folder"), std::string::npos) << f.output;
  EXPECT_EQ(std::count(f.output.begin(), f.output.end(), '\n'), 1) << f.output;
  EXPECT_EQ(f.output.find("solved"), std::string::npos) << f.output;
}

namespace {

/// A chain of `n` links straight up (link l at z = l mm), a 0.5 mm cube on every link, and an
/// obstacle 'probe' 0.05 mm beside link `near`'s cube (closer than p = 0.1 mm).
std::string boxed_chain_scene(int n, int near) {
  std::string xml = "<scene><parameters precision='0.0001'/><robot name='chain'>";
  for (int l = 0; l < n; ++l) xml += "<link name='l" + std::to_string(l) + "'><box size='0.0005 0.0005 0.0005'/></link>";
  for (int j = 1; j < n; ++j)
    xml += "<joint name='j" + std::to_string(j) + "' type='revolute' parent='l" + std::to_string(j - 1) + "' child='l" +
           std::to_string(j) + "'><origin xyz='0 0 0.001'/><limit lower='-1' upper='1' effort='1'/></joint>";
  std::string q;
  for (int j = 1; j < n; ++j) q += "0 ";
  xml += "</robot><obstacle name='probe'><box size='0.0001 0.0001 0.0001' xyz='0.00035 0 " +
         std::to_string(0.001 * near) + "'/></obstacle><task name='t'><start t='0' q='" + q + "'/><goal t='1' q='" + q +
         "'/></task></scene>";
  return xml;
}

}  // namespace

// Fails if check tests the 5·10^7 link pairs of the chain one by one (it took minutes), or if
// the broad phase misses the one pair within p.
TEST(Cli, CheckOfTenThousandBoxedLinksTakesSeconds) {
  const fs::path scene = out_dir() / "chain.xml";
  std::ofstream(scene) << boxed_chain_scene(10000, 5000);
  // CPU seconds of the child, not wall time: the bound guards against a quadratic check and
  // must not fail because the machine is loaded.
  const double cpu0 = children_cpu_seconds();
  Exec r = run("check " + scene.string());
  const double seconds = children_cpu_seconds() - cpu0;
  EXPECT_EQ(r.status, 0) << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find("nearest: obstacle 'probe' at "), std::string::npos) << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find("note: link 'l5000' and obstacle 'probe' are within p"), std::string::npos)
      << r.output.substr(0, 2000);
  EXPECT_LT(seconds, 10.0);
}

namespace {

/// Every file under `d` (recursively), for messages.
std::string listing(const fs::path& d) {
  std::string s;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(d, ec); it != fs::recursive_directory_iterator(); it.increment(ec))
    s += it->path().string() + "\n";
  return s;
}

/// Whether anything under `d` looks like a result or a temporary (a file, a *.tmp* entry).
bool leaves_anything(const fs::path& d) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(d, ec); it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file() || it->path().filename().string().find(".tmp") != std::string::npos) return true;
  return false;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

/// Whether process `pid` catches SIGTERM: its handler is installed (the SigCgt mask of
/// /proc/PID/status has bit SIGTERM − 1).
static bool catches_sigterm(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (SIGTERM - 1)) & 1;
  return false;
}

/// Waits (at most 60 s) until child `pid` has installed its SIGTERM handler.
static void wait_for_sigterm_handler(pid_t pid) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!catches_sigterm(pid) && seconds_since(t0) < 60) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_TRUE(catches_sigterm(pid)) << "no SIGTERM handler after 60 s";
}

/// User + system CPU seconds child `pid` has used so far (/proc/PID/stat, fields 14 and 15).
static double cpu_seconds_of(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));  // after "pid (comm) "
  std::string field;
  double ticks = 0;
  for (int k = 3; k <= 15 && fields >> field; ++k)
    if (k >= 14) ticks += std::stod(field);
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

/// Sends SIGTERM to child `pid` and expects it to exit with 143 and to say on stderr (written
/// to `log`) that it was interrupted and wrote nothing; `where` names what was running. "At
/// once" is measured in the child's CPU seconds after the signal (under 1 s), so a loaded
/// machine does not fail it; a wall bound of 30 s catches a hang.
static void expect_sigterm_ends(pid_t pid, const fs::path& log, const char* where) {
  const double cpu_before = cpu_seconds_of(pid);
  const auto signalled = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  auto sec = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  EXPECT_LT(sec(usage.ru_utime) + sec(usage.ru_stime) - cpu_before, 1.0) << where << " (CPU seconds after the signal)";
  EXPECT_LT(seconds_since(signalled), 30.0) << where;
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << " instead of exiting";
  EXPECT_EQ(WEXITSTATUS(status), 143);
  const std::string message = slurp(log);
  EXPECT_NE(message.find("tvplan: interrupted by SIGTERM; nothing written"), std::string::npos) << message;
}

// Fails if SIGTERM kills tvplan without its handler (no message, temporaries left), if the
// staged folder or its files survive, or if the exit status is not 128 + 15.
TEST(Cli, SigtermStopsTheRunRemovesItsTemporariesAndSaysSo) {
  const fs::path d = out_dir();
  const fs::path target = d / "new" / "folder";  // neither exists: nothing may be left of either
  const fs::path log = d / "stderr.txt";
  // Precision 1e-6 (the least p, io/limits.h): sliding-door's first rating alone takes more than
  // 15 s, so only the signal ends the run.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    const std::string scene = src("scenes/thesis/sliding-door.xml");
    execl(TVPLAN_BINARY, TVPLAN_BINARY, "plan", scene.c_str(), "--precision", "1e-6", "-q", "-o", target.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the run has staged its folder (the handlers are installed by then), then ~0.5 s.
  const auto t0 = std::chrono::steady_clock::now();
  bool staged = false;
  while (!staged && seconds_since(t0) < 20) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(d / "new", ec))
      staged = staged || e.path().filename().string().find("folder.tmp-") == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(staged) << listing(d);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  expect_sigterm_ends(pid, log, "the signal is honoured inside the rating");
  EXPECT_FALSE(fs::exists(target)) << listing(d);
  EXPECT_FALSE(fs::exists(d / "new")) << "a parent the run created is removed too\n" << listing(d);
}

// Fails if `tvplan verify` has no SIGTERM handler (killed by the signal, no message), or if the
// handler's flag is not asked while the long CSV is read and checked (exit long after).
TEST(Cli, SigtermStopsAVerifyOfALongTrajectory) {
  const fs::path d = out_dir();
  // 2.5·10^5 samples: reading and checking them takes seconds.
  Exec planned = run("plan " + src("scenes/demo.xml") + " --no-render -q --dt 4e-5 -o " + (d / "long").string());
  ASSERT_EQ(planned.status, 0) << planned.output;
  const fs::path log = d / "stderr.txt";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    const std::string scene = src("scenes/demo.xml"), csv = (d / "long" / "demo.csv").string();
    execl(TVPLAN_BINARY, TVPLAN_BINARY, "verify", scene.c_str(), csv.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  wait_for_sigterm_handler(pid);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the reading and checking
  expect_sigterm_ends(pid, log, "the signal is honoured while reading and checking");
}

// Fails if the CSV and base points written before the summary stay behind when the summary
// cannot be written (the set is all or nothing).
TEST(Cli, BlockedSummaryPathLeavesNoResult) {
  const fs::path d = out_dir();
  const fs::path target = d / "result";
  fs::create_directories(target / "demo.summary.json");  // a folder where the summary must go
  Exec r = run(src("scenes/demo.xml") + " --no-render -q -o " + target.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_FALSE(fs::exists(target / "demo.csv")) << listing(d);
  EXPECT_FALSE(fs::exists(target / "demo.basepoints.csv")) << listing(d);
  EXPECT_FALSE(leaves_anything(d)) << listing(d);
}

// Fails if a commit into an existing folder that cannot take one of the files (a folder in the
// summary's place) leaves part of the new set there, or loses the old files it was to replace.
TEST(Cli, AFailedCommitIntoAnExistingFolderKeepsTheOldSet) {
  const fs::path d = out_dir();
  const fs::path target = d / "result";
  fs::create_directories(target / "demo.summary.json" / "inside");
  std::ofstream(target / "demo.csv") << "old trajectory\n";
  std::ofstream(target / "demo.basepoints.csv") << "old base points\n";
  Exec r = run(src("scenes/demo.xml") + " --no-render -q -o " + target.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("cannot move the outputs into place"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(target / "demo.csv"), "old trajectory\n");
  EXPECT_EQ(slurp(target / "demo.basepoints.csv"), "old base points\n");
  EXPECT_TRUE(fs::is_directory(target / "demo.summary.json" / "inside"));
  std::vector<std::string> entries;
  for (const auto& e : fs::directory_iterator(d)) entries.push_back(e.path().filename().string());
  EXPECT_EQ(entries, std::vector<std::string>{"result"}) << listing(d);
}

/// tests/scenes/resting_near_table.xml with the block's start 1 mm into the table (both tasks),
/// written into `d`.
fs::path sunk_block_scene(const fs::path& d) {
  std::string scene = slurp(src("tests/scenes/resting_near_table.xml"));
  const std::string resting = "q=\"0.052 -0.3\"", sunk = "q=\"0.049 -0.3\"";
  for (size_t at; (at = scene.find(resting)) != std::string::npos;) scene.replace(at, resting.size(), sunk);
  const fs::path file = d / "sunk.xml";
  std::ofstream(file) << scene;
  return file;
}

// Fails if a refused start leaves the output folder (or a temporary) behind.
TEST(Cli, RefusedStartCreatesNoFolder) {
  const fs::path d = out_dir();
  const fs::path scene = sunk_block_scene(d);
  const fs::path target = d / "out" / "sunk";
  // The block starts 1 mm into the table: resting there is not free (FORMAT.md, Clearance).
  Exec r = run(scene.string() + " --no-render -q -o " + target.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("start: resting there"), std::string::npos) << r.output;
  // The refusal names what collides and when (fails if solve() does not).
  EXPECT_NE(r.output.find("; link 'block' collides with obstacle 'table' at t = 0.016 s"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(d / "out")) << listing(d);
}

// Issue 19 item 2: check, rate, plan and verify apply one clearance criterion. A block resting
// 2 mm above a table at p = 10 mm is valid for check (a note, not a warning, about the pair
// within p), free for rate, planned (leaving the table, and sliding along it 2 mm above it) and
// verified at 1 ms sampling; the same block 1 mm into the table is refused by all of them.
// Fails if any of the four calls the 2 mm rest colliding (section 7.4's rule alone) or the
// penetrating one free.
TEST(CliClearance, CheckRatePlanAndVerifyAgreeOnABlockResting2mmAboveATable) {
  const fs::path d = out_dir();
  const std::string scene = src("tests/scenes/resting_near_table.xml");
  Exec check = run("check " + scene);
  EXPECT_EQ(check.status, 0) << check.output;
  EXPECT_NE(check.output.find("  note: link 'block' and obstacle 'table' are within p = 0.01 m"), std::string::npos)
      << check.output;
  EXPECT_EQ(check.output.find("NOT FREE"), std::string::npos) << check.output;
  for (const std::string task : {"leave", "slide"}) {
    SCOPED_TRACE(task);
    const std::string which = task == "leave" ? " --task 0" : " --task 1";
    EXPECT_EQ(run("rate " + scene + which).status, 0);
    Exec plan = run(scene + which + " --dt 0.001 --no-render -q -o " + d.string());
    EXPECT_EQ(plan.status, 0) << plan.output;
    const std::string csv = (d / ("resting_near_table." + task + ".csv")).string();
    Exec verify = run("verify " + scene + " " + csv + which);
    EXPECT_EQ(verify.status, 0) << verify.output;
  }
  const fs::path sunk = sunk_block_scene(d);
  Exec refused = run("check " + sunk.string());
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("NOT FREE AT REST (plan refuses it): link 'block' collides with obstacle 'table'"),
            std::string::npos)
      << refused.output;
  EXPECT_EQ(run("rate " + sunk.string()).status, 1);
  EXPECT_EQ(run(sunk.string() + " --no-render -q -o " + (d / "sunk").string()).status, 2);
}

// Fails if a folder that cannot be written is found only after planning (it used to cost the
// whole run first), or if anything is left in it.
TEST(Cli, UnwritableFolderIsRefusedBeforePlanning) {
  const double cpu0 = children_cpu_seconds();  // CPU, not wall: must hold on a loaded machine
  // dlr-asteroids plans for seconds; the refusal must come before that (loading is quick).
  Exec r = run(src("scenes/thesis/dlr-asteroids.xml") + " --no-render -q -o /proc/self/tvplan-out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_LT(children_cpu_seconds() - cpu0, 3.0) << r.output;  // planning it takes 5 s or more
  if (geteuid() != 0) {  // root writes into read-only folders: the probe cannot fail there
    const fs::path d = out_dir();
    fs::permissions(d, fs::perms::owner_read | fs::perms::owner_exec);
    Exec ro = run(src("scenes/demo.xml") + " --no-render -q -o " + d.string());
    fs::permissions(d, fs::perms::owner_all);
    EXPECT_EQ(ro.status, 2) << ro.output;
    EXPECT_NE(ro.output.find("not writable"), std::string::npos) << ro.output;
  }
}

// Fails if a sample spacing giving billions of samples is accepted (it ran out of memory) or
// if the message does not name the limit.
TEST(Cli, AbsurdSampleCountIsRefusedUpFront) {
  const fs::path d = out_dir();
  const double cpu0 = children_cpu_seconds();
  Exec r = run(src("scenes/demo.xml") + " --no-render -q --dt 1e-9 -o " + (d / "o").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("more than the limit of 1e+06"), std::string::npos) << r.output;
  EXPECT_LT(children_cpu_seconds() - cpu0, 2.0);
  EXPECT_FALSE(fs::exists(d / "o")) << listing(d);
}

// Fails if a command-line precision below what the scene's extent resolves, or a random set
// beyond its limit, is accepted (a --precision 1e-9 rate grew to gigabytes): the options are
// held to the limits a scene's own parameters are held to (io/limits.h).
TEST(Cli, CommandLineParametersAreHeldToTheSceneLimits) {
  const fs::path d = out_dir();
  Exec p = run("rate " + src("scenes/thesis/puma-detour.xml") + " --precision 1e-9");
  EXPECT_EQ(p.status, 2) << p.output;
  EXPECT_NE(p.output.find("--precision: 1e-09 m is below the least precision 1e-06 m"), std::string::npos) << p.output;
  Exec r = run(src("scenes/demo.xml") + " --no-render -q --random-set 1000000 -o " + (d / "o").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--random-set: 1000000 is above the limit of 100000"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "o")) << listing(d);
}

// Fails if the time limit does not reach into the ratings: with p = 1e-6 (the least p)
// sliding-door's first rating alone takes more than 15 s, and the run must still end about when the limit says, with the best trajectory.
TEST(Cli, TimeLimitStopsARatingThatWouldTakeHours) {
  const fs::path d = out_dir();
  // One thread and its CPU seconds, so that a loaded machine (wall time stretched) cannot fail it,
  // while a limit that waits for the 15 s rating still does.
  const double cpu0 = children_cpu_seconds();
  Exec r = run(src("scenes/thesis/sliding-door.xml") + " -q --threads 1 --precision 1e-6 --time-limit 1 -o " + d.string());
  EXPECT_LT(children_cpu_seconds() - cpu0, 1 + 1.5) << r.output;  // the limit, plus loading and writing
  EXPECT_EQ(r.status, 1) << r.output;
  auto j = nlohmann::json::parse(slurp(d / "sliding-door.summary.json"));
  EXPECT_EQ(j["planner_status"], "time limit");
  EXPECT_TRUE(j["verification_skipped"].get<bool>());
  EXPECT_TRUE(fs::exists(d / "sliding-door.csv"));
}

// Fails if an unsolved plan reports only ratings: it must name the colliding pairs and the time
// of its worst section (issue 19 item 3), on stdout and in the summary. A wall through the
// table of tests/scenes/resting_near_table.xml blocks the block's slide at every height, so no
// trajectory of task "slide" is free, however long the search runs (the limit only bounds it).
TEST(Cli, AnUnsolvedPlanNamesWhatCollidesAndWhen) {
  const fs::path d = out_dir();
  std::string scene = slurp(src("tests/scenes/resting_near_table.xml"));
  const std::string wall = "<obstacle name=\"wall\"><box size=\"0.05 2 4\"/></obstacle>\n  ";
  scene.insert(scene.find("<task name=\"leave\""), wall);
  std::ofstream(d / "blocked.xml") << scene;
  Exec r = run((d / "blocked.xml").string() + " --task 1 --no-render --time-limit 2 -o " + (d / "o").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("not free: section "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" s, colliding: link 'block' and obstacle 'wall';"), std::string::npos) << r.output;
  auto j = nlohmann::json::parse(slurp(d / "o" / "blocked.slide.summary.json"));
  ASSERT_TRUE(j.contains("not_free")) << j.dump(2);
  EXPECT_NE(j["not_free"].get<std::string>().find("worst at t = "), std::string::npos);
}

// Fails if task 1's files overwrite task 0's in one folder (issue 19, item 5).
TEST(Cli, EachTaskOfASceneHasItsOwnFiles) {
  const fs::path d = out_dir();
  for (const char* task : {"0", "1"})
    ASSERT_EQ(run(src("scenes/examples/two_robots.xml") + " --no-render -q --task " + task + " -o " + d.string()).status, 0);
  for (const char* f : {"two_robots.raise.csv", "two_robots.raise.basepoints.csv", "two_robots.raise.summary.json",
                        "two_robots.traverse.csv", "two_robots.traverse.basepoints.csv", "two_robots.traverse.summary.json"})
    EXPECT_TRUE(fs::exists(d / f)) << f << "\n" << listing(d);
  EXPECT_FALSE(fs::exists(d / "two_robots.csv"));
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "two_robots.traverse.summary.json"))["task"].get<int>(), 1);
}

namespace {

/// Every (scene, task) under scenes/.
std::vector<std::pair<std::string, int>> every_scene_task() {
  std::vector<std::pair<std::string, int>> out;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(src("scenes")))
    if (e.path().extension() == ".xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    // Seed 001's corridors are team scenes by design: one task planned with the other robots
    // resting at their starts is blocked (rooms-5's r1 must enter the room r2 starts in), and a
    // team plan takes minutes; so are their twice-size variants (-2x). tools/bench-teams plans
    // them; TeamScenes tests their ends.
    const std::string stem = f.stem().string();
    const std::string floor = stem.size() > 3 && stem.substr(stem.size() - 3) == "-2x" ? stem.substr(0, stem.size() - 3) : stem;
    if (f.parent_path().filename() == "teams" && (floor == "cyclic-corridor" || floor == "rooms" || floor == "rooms-5")) continue;
    const std::string text = slurp(f);
    int tasks = 0;
    for (size_t at = text.find("<task"); at != std::string::npos; at = text.find("<task", at + 1)) ++tasks;
    for (int t = 0; t < tasks; ++t) out.emplace_back(fs::relative(f, src("")).string(), t);
  }
  return out;
}

class EveryScene : public ::testing::TestWithParam<std::pair<std::string, int>> {};

}  // namespace

// Fails if a shipped scene does not plan (issue 20: the examples exited 2).
TEST_P(EveryScene, Plans) {
  const auto& [scene, task] = GetParam();
  const fs::path d = out_dir();
  Exec r = run(src(scene) + " --no-render -q --threads 1 --task " + std::to_string(task) + " -o " + d.string());
  EXPECT_EQ(r.status, 0) << scene << " task " << task << ":\n" << r.output;
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryScene, ::testing::ValuesIn(every_scene_task()),
                         [](const ::testing::TestParamInfo<std::pair<std::string, int>>& info) {
                           std::string name = info.param.first + "_" + std::to_string(info.param.second);
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

// ---------------------------------------------------------------------------------------------
// Issue 19: check and rate name what they find.

TEST(CliCheck, NamesTheNearestBodyTheHoldingEffortAndTheMasses) {
  // Fails if check drops the nearest body, the effort of holding at rest or the masses. Demo:
  // at shoulder 30° the forearm is nearest the base; holding needs cos 30° · 23.4 N·m.
  Exec r = run("check " + src("scenes/demo.xml"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("nearest: link 'forearm' at 0.439348 m from link 'base'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("held at rest: joint 'shoulder' needs |tau| 20.3047"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("link 'forearm': mass 2.7 kg, centre of mass (0.2, 0, 0) m"), std::string::npos) << r.output;
}

TEST(CliCheck, NamesWhatIsNotFreeAtRestAndNotesPairsWithinPWithTheXmlThatExcludesThem) {
  // Fails if check misses the rail lying on its table (not free at rest: plan refuses it) or
  // the cable guide 5 mm beside the carriage (within p at both ends: noted), or prints an
  // exclusion that does not make the scene plannable. Since the clearance criterion (FORMAT.md,
  // Clearance), the guide needs no exclusion: it moves with the carriage 5 mm from it, far
  // more than the finest bisection's safety distances.
  Exec r = run("check " + src("tests/scenes/bolted_slider.xml"));
  EXPECT_EQ(r.status, 2) << r.output;  // the rail touches the table at start and goal
  const std::string obstacle_xml = "<exclude_obstacle link=\"rail\" obstacle=\"table\"/>";
  const std::string self_xml = "<self_collision><exclude link1=\"carriage\" link2=\"cable\"/></self_collision>";
  EXPECT_NE(r.output.find("NOT FREE AT REST (plan refuses it): link 'rail' collides with obstacle 'table'"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("      " + obstacle_xml + "\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("note: link 'carriage' and link 'cable' are within p"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("    " + self_xml + "\n"), std::string::npos) << r.output;
  EXPECT_EQ(run("rate " + src("tests/scenes/bolted_slider.xml")).status, 1);
  // With the rail's exclusion alone: valid, free, planned and verified.
  fs::path d = out_dir();
  std::string scene = slurp(src("tests/scenes/bolted_slider.xml"));
  const std::string marker = "<!-- EXCLUSIONS -->";
  scene.replace(scene.find(marker), marker.size(), obstacle_xml);
  { std::ofstream(d / "bolted.xml") << scene; }
  Exec fixed = run("check " + (d / "bolted.xml").string());
  EXPECT_EQ(fixed.status, 0) << fixed.output;
  EXPECT_EQ(fixed.output.find("NOT FREE"), std::string::npos) << fixed.output;
  Exec rate = run("rate " + (d / "bolted.xml").string());
  EXPECT_EQ(rate.status, 0) << rate.output;
  Exec plan = run((d / "bolted.xml").string() + " --no-render -o " + d.string());
  EXPECT_EQ(plan.status, 0) << plan.output;
  EXPECT_EQ(run("verify " + (d / "bolted.xml").string() + " " + (d / "bolted.csv").string()).status, 0);
  // With both exclusions nothing is noted.
  scene.replace(scene.find(obstacle_xml), obstacle_xml.size(), self_xml + obstacle_xml);
  { std::ofstream(d / "bolted.xml") << scene; }
  Exec both = run("check " + (d / "bolted.xml").string());
  EXPECT_EQ(both.status, 0) << both.output;
  EXPECT_EQ(both.output.find("note:"), std::string::npos) << both.output;
}

TEST(CliRate, NamesTheCollidingPairOfASectionThatIsNotFree) {
  // Fails if rate prints only numbers: the straight slide through the wall must name the
  // carriage and the wall, at the worst instant and at the first collision.
  Exec r = run("rate " + src("tests/scenes/blocked_goal.xml"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("section 0 worst at t = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("colliding: link 'carriage' and obstacle 'wall';"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("first: link 'carriage' collides with obstacle 'wall' at t = "), std::string::npos) << r.output;
}

TEST(CliConveyor, TheConveyorExamplePlansAndVerifies) {
  // Fails if the stream of parts, the exclusion of the column's plinth or the formula
  // functions break the example: it must plan (exit 0) and verify. The straight motion meets
  // part.0, so rate names it.
  fs::path d = out_dir();
  const std::string scene = src("scenes/examples/conveyor.xml");
  Exec rate = run("rate " + scene);
  EXPECT_EQ(rate.status, 1) << rate.output;
  EXPECT_NE(rate.output.find("link 'gripper' and obstacle 'part.0'"), std::string::npos) << rate.output;
  Exec plan = run(scene + " --no-render -o " + d.string());
  EXPECT_EQ(plan.status, 0) << plan.output;
  Exec verify = run("verify " + scene + " " + (d / "conveyor.csv").string());
  EXPECT_EQ(verify.status, 0) << verify.output;
}

// ---------------------------------------------------------------------------------------------
// DKP, the second planner (issue 16, seed 002).

TEST(CliDkp, PlansWritesTheSameOutputsAndAPathPicture) {
  const fs::path out = out_dir();
  const Exec r = run("plan " + src("scenes/mobile/disk-among-moving-disks.xml") + " -q -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {".csv", ".basepoints.csv", ".summary.json", "-scene.png", "-torque.png", "-path.png"})
    EXPECT_TRUE(fs::exists(out / (std::string("disk-among-moving-disks") + f))) << f;
  const auto summary = nlohmann::json::parse(slurp(out / "disk-among-moving-disks.summary.json"));
  EXPECT_EQ(summary["planner"], "dkp");
  EXPECT_EQ(summary["verification"]["ok"], true);
  // verify needs to be told that the arrival may come before the goal time.
  const std::string csv = (out / "disk-among-moving-disks.csv").string();
  EXPECT_EQ(run("verify --planner dkp " + src("scenes/mobile/disk-among-moving-disks.xml") + " " + csv).status, 0);
}

// The base-point planner meets given end velocities (issue 17) but not a goal of any velocity
// (`velocity="free"`, DKP's study): refused with the task's file:line, exit 2, no output.
TEST(CliDkp, TheBasePointPlannerRefusesAFreeGoalVelocity) {
  const fs::path dir = out_dir();
  fs::create_directories(dir);
  std::string text = slurp(src("scenes/mobile/disk-among-moving-disks.xml"));
  const std::string goal = "<goal t=\"30\" q=\"4 0\"/>";
  ASSERT_NE(text.find(goal), std::string::npos);
  text.replace(text.find(goal), goal.size(), "<goal t=\"30\" q=\"4 0\" velocity=\"free\"/>");
  const fs::path scene = dir / "free-goal-velocity.xml";
  std::ofstream(scene) << text;
  const Exec r = run("plan --planner base_points " + scene.string() + " -q --no-render -o " + (dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("free-goal-velocity.xml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("needs the goal velocity given"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// ---------------------------------------------------------------------------------------------
// A differential drive planned by the base-point planner (issue 16): the trajectory written has
// no lateral velocity and keeps the wheel bounds at every CSV sample, and verify accepts it.

TEST(CliDifferentialDrive, PlansTheDoorwayWithoutLateralVelocity) {
  const fs::path out = out_dir();
  const std::string scene_file = src("scenes/mobile/doorway.xml");
  const Exec r = run("plan " + scene_file + " -q --no-render -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const tvplan::Scene scene = tvplan::load_scene(scene_file);
  const tvplan::RobotModel& robot = scene.robots[0];
  const tvplan::PlanarBase& base = *robot.planar_base;
  const std::string csv = (out / "doorway.csv").string();
  const tvplan::SampledTrajectory s = tvplan::read_trajectory_csv(csv, robot);
  ASSERT_GT(s.t.size(), 1000u);  // a sample every 10 ms over 14 s
  const double half = base.differential_drive->wheel_separation / 2;
  for (const tvplan::TrajectoryState& st : s.states) {
    const double th = st.q[base.dof_heading], vx = st.qd[base.dof_x], vy = st.qd[base.dof_y];
    // tolerance: the CSV's printed digits
    EXPECT_LT(std::abs(-vx * std::sin(th) + vy * std::cos(th)), 1e-9);
    const double forward = vx * std::cos(th) + vy * std::sin(th), turn = st.qd[base.dof_heading] * half;
    EXPECT_LE(std::abs(forward) + std::abs(turn), base.differential_drive->max_wheel_speed * (1 + 1e-9));
  }
  EXPECT_EQ(run("verify " + scene_file + " " + csv).status, 0);
}

TEST(CliDifferentialDrive, DkpRefusesADifferentialDrive) {
  const Exec r = run("plan --planner dkp " + src("scenes/mobile/doorway.xml") + " -q --no-render -o " + out_dir().string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("doorway.xml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("differential drive"), std::string::npos) << r.output;
}

// Issue 17: --initial-basepoints starts the search from a given trajectory. A solved plan's own
// base points are already free, so the search must keep them (fails if the option is ignored:
// the demo's straight trajectory collides, so a search from it moves its base points); a file
// whose first row is not the task's start, or whose goal time differs, is bad input.
TEST(Cli, InitialBasepointsStartTheSearchAndMustMeetTheTask) {
  const fs::path d = out_dir();
  const std::string scene = src("scenes/demo.xml");
  ASSERT_EQ(run("plan " + scene + " -q --no-render -o " + (d / "a").string()).status, 0);
  const std::string bp = (d / "a/demo.basepoints.csv").string();
  const Exec r = run("plan " + scene + " -q --no-render --initial-basepoints " + bp + " -o " + (d / "b").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(slurp(d / "b/demo.basepoints.csv"), slurp(bp));
  const auto j = nlohmann::json::parse(slurp(d / "b/demo.summary.json"));
  EXPECT_EQ(j["moves"].get<long long>(), 0) << j.dump();
  EXPECT_EQ(run("verify " + scene + " " + (d / "b/demo.csv").string()).status, 0);

  // The rows of the plan's base points; a start moved, and a goal at another configuration.
  std::vector<std::string> rows;
  std::istringstream in(slurp(bp));
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  ASSERT_GE(rows.size(), 3u);
  fs::create_directories(d / "bad");
  auto write = [&](const std::string& name, size_t row, const std::string& replacement) {
    std::ofstream f(d / "bad" / name);
    for (size_t i = 0; i < rows.size(); ++i) f << (i == row ? replacement : rows[i]) << "\n";
  };
  write("start.csv", 1, "0,0.1,0");
  write("goal.csv", rows.size() - 1, rows.back().substr(0, rows.back().find(',')) + ",0.5,0");
  for (const char* f : {"start.csv", "goal.csv"}) {
    const fs::path out = d / (std::string("out-") + f);
    const Exec b = run("plan " + scene + " -q --no-render --initial-basepoints " + (d / "bad" / f).string() + " -o " + out.string());
    EXPECT_EQ(b.status, 2) << f << ": " << b.output;
    EXPECT_EQ(std::count(b.output.begin(), b.output.end(), '\n'), 1) << b.output;
    EXPECT_NE(b.output.find((d / "bad" / f).string() + ":"), std::string::npos) << b.output;
    EXPECT_FALSE(fs::exists(out / "demo.csv")) << f;
  }
}

// `rate` counts the velocity/acceleration limit rating r_l: the lift of torque_only.xml with a
// generous effort but 30 °/s cannot cover 180° in 4 s, so it is not free (it was called free).
TEST(Cli, RateCountsTheVelocityLimits) {
  const fs::path d = out_dir();
  std::string scene = slurp(src("tests/scenes/torque_only.xml"));
  const std::string limit = "effort=\"10\" velocity=\"180\"";
  ASSERT_NE(scene.find(limit), std::string::npos);
  scene.replace(scene.find(limit), limit.size(), "effort=\"1000\" velocity=\"30\"");
  std::ofstream(d / "slow_lift.xml") << scene;
  const Exec r = run("rate " + (d / "slow_lift.xml").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("total: collision 0, torque 0, limits "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(not free)"), std::string::npos) << r.output;
}

// Issue 21 item 1: a task proven to have no solution (verify/doomed.h) says so in its status,
// on stdout and in summary.json, and keeps exit status 1 (planned, not solved). Fails if the
// proof is lost, or the exit status or the summary's "infeasible" object changes.
TEST(Cli, SaysWhenTheStartIsProvenDoomed) {
  fs::path d = out_dir();
  Exec r = run("plan " + src("tests/scenes/doomed_wall.xml") + " -o " + d.string() + " --no-render");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("doomed_wall: infeasible: the start is doomed (every motion within the limits from rest there "
                          "collides with wall (link link1) at t = "),
            std::string::npos)
      << r.output;
  auto j = nlohmann::json::parse(slurp(d / "doomed_wall.summary.json"));
  EXPECT_EQ(j["status"].get<std::string>().rfind("infeasible: the start is doomed", 0), 0u) << j["status"];
  EXPECT_FALSE(j["solved"].get<bool>());
  EXPECT_EQ(j["infeasible"]["end"], "start");
  EXPECT_EQ(j["infeasible"]["obstacle"], "wall");
  EXPECT_EQ(j["infeasible"]["link"], "link1");
  EXPECT_GT(j["infeasible"]["t"].get<double>(), 2.8);
}

// The method that proved it is named: the reach box for doomed_wall.xml, phase space for the thin
// wall, which the reach box cannot prove (tests/scenes/doomed_thin_wall.xml).
TEST(Cli, SaysWhichMethodProvedTheTaskInfeasible) {
  fs::path d = out_dir();
  Exec r = run("plan " + src("tests/scenes/doomed_thin_wall.xml") + " -o " + d.string() + " --no-render");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("infeasible: the start is doomed (every motion within the limits from rest there collides by t = "),
            std::string::npos)
      << r.output;
  auto j = nlohmann::json::parse(slurp(d / "doomed_thin_wall.summary.json"));
  EXPECT_EQ(j["infeasible"]["method"], "phase space");
  EXPECT_EQ(j["infeasible"]["obstacle"], "wall");
  Exec box = run("plan " + src("tests/scenes/doomed_wall.xml") + " -o " + d.string() + " --no-render");
  EXPECT_EQ(box.status, 1) << box.output;
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "doomed_wall.summary.json"))["infeasible"]["method"], "reach box");
}
