// A test fixture for end-to-end tests of the pathlab command line: a fresh temporary directory per
// test (removed afterwards), files written into it, and the CLI run with a timeout so a hang is a
// failure rather than a stuck CI. Shared by every test binary that drives PATHLAB_BINARY.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace pathlab::test {

struct CliRun {
  int status = -1;  // exit status, or -1 if killed by a signal
  std::string out, err;
  double seconds = 0;
};

class CliFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("pathlab_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_suite()->name() + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::string p = path(name);
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  static std::string slurp(const std::string& file) {
    std::ifstream f(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  }

  // Runs `pathlab ARGS`, with `env` (e.g. "VAR=1") in front when given.
  CliRun run(const std::string& args, int timeoutSeconds = 120, const std::string& env = "") const {
    return runShell(env + " timeout " + std::to_string(timeoutSeconds) + " " + binaryWith(args));
  }
  // Runs `pathlab ARGS` and sends it SIGINT after `seconds` (then waits for it to exit).
  CliRun runInterrupted(const std::string& args, double seconds) const {
    return runShell("bash -c '" + binaryWith(args) + " & pid=$!; sleep " +
                    std::to_string(seconds) + "; kill -INT $pid 2>/dev/null; wait $pid; exit $?'");
  }

  // A render killed by SIGINT at pseudo-random moments and resumed from its checkpoint until it
  // finishes: `args` render to `output` (without --checkpoint/--resume); the first six runs are
  // interrupted after 0.05 s + a fraction in [0.1, 0.45) of `renderSeconds` (a fixed schedule
  // from `seed`), each checkpointing after every pass (--checkpoint-every 0) and at the
  // interrupt, then the render is let finish. If an attempt finishes before two interrupts
  // landed (the machine is fast or idle), it starts over with earlier interrupts. Fails the test
  // on any exit status other than 0, 130 (interrupted and saved) or -1 (the signal came before
  // the handler was installed).
  struct InterruptedRender {
    bool finished = false;
    int interrupted = 0;
  };
  InterruptedRender renderWithInterrupts(const std::string& args, const std::string& output,
                                         const std::string& checkpoint, double renderSeconds,
                                         unsigned seed) const {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> fraction(0.1, 0.45);
    InterruptedRender result;
    for (int attempt = 0; attempt < 4 && !(result.finished && result.interrupted >= 2);
         ++attempt) {
      std::filesystem::remove(checkpoint);
      std::filesystem::remove(output);
      result = InterruptedRender();
      const double scale = renderSeconds / double(1 << attempt);
      for (int runs = 0; !result.finished && runs < 40; ++runs) {
        const bool resume = std::filesystem::exists(checkpoint);
        const double after = runs < 6 ? 0.05 + fraction(rng) * scale : 0;
        const std::string a = args + " -o " + output + " --checkpoint " + checkpoint +
                              " --checkpoint-every 0" + (resume ? " --resume " + checkpoint : "");
        CliRun r = after > 0 ? runInterrupted(a, after) : run(a);
        if (r.status == 0) {
          result.finished = true;
        } else {
          EXPECT_TRUE(r.status == 130 || r.status == -1) << r.status << r.err;
          if (r.status != 130 && r.status != -1) return result;
          if (r.status == 130) ++result.interrupted;
        }
      }
    }
    return result;
  }

  std::filesystem::path dir_;

 private:
  std::string binaryWith(const std::string& args) const {
    return std::string(PATHLAB_BINARY) + " " + args + " >" + path("stdout.txt") + " 2>" +
           path("stderr.txt");
  }
  CliRun runShell(const std::string& cmd) const {
    auto t0 = std::chrono::steady_clock::now();
    int rc = std::system(cmd.c_str());
    CliRun r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    r.out = slurp(path("stdout.txt"));
    r.err = slurp(path("stderr.txt"));
    return r;
  }
};

}  // namespace pathlab::test
