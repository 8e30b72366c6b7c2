#pragma once
// Shared checks of the robustness suite: run the real binary under `timeout`, and verify
// that a refused input gives the documented exit code, one ERROR line naming the file and
// the problem, no signal, no sanitizer report, and no created or changed file.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "support/Rasters.hpp"
#include "support/TestSupport.hpp"

namespace heatcover::test {

// No check here depends on how fast the machine is: a run is bounded only by a kill
// timeout (kHangTimeoutS, far beyond any expected run on a loaded 2-core machine or under
// the sanitizers), and a killed run is reported as a hang. Speed lives in BENCHMARKS.md.
constexpr int kHangTimeoutS = 300;

struct BoundedRun {
  RunResult r;
  int kill_after_s = 0;
  bool timed_out() const { return r.exit_code == 124 || r.exit_code == 137; }
};

// heatcover with args under `timeout -s KILL <kill_after_s>` (shell_prefix goes before, e.g. "cd D &&");
// binary: another copy of heatcover to run (default the one under test).
BoundedRun run_bounded(const std::vector<std::string>& args, const std::string& shell_prefix = "",
                       int kill_after_s = kHangTimeoutS, const std::string& binary = "");

// Name -> size:hash of every file under dir (recursively), to detect created/changed files.
std::map<std::string, std::string> folder_state(const std::string& dir);

// The checks every run shares: not killed as a hang, no signal, no sanitizer report.
::testing::AssertionResult finished_cleanly(const BoundedRun& run);

// A refused input: exit `code`, exactly one "ERROR:" line on stderr, containing every
// word of `words` (case-insensitive).
::testing::AssertionResult refused(const BoundedRun& run, int code, const std::vector<std::string>& words);

// Runs args in a folder and checks refusal plus: no file in `dir` created or changed.
::testing::AssertionResult refused_without_trace(const std::string& dir, const std::vector<std::string>& args,
                                                 int code, const std::vector<std::string>& words);

// Runs args and checks success (exit 0), not killed as a hang.
::testing::AssertionResult succeeds(const std::vector<std::string>& args);

// True when `heatcover <command> --help` lists the option.
bool command_has_option(const std::string& command, const std::string& option);

// The bundled Haiti sample (UTM 18N, 515 x 403 px of 5 m, 4 bands) and its labels.
std::string sample_image();
std::string sample_labels();

}  // namespace heatcover::test
