#pragma once
// Helpers for tests that run the real binary and other real clients.
#include <functional>
#include <string>
#include <vector>

namespace heatcover::test {

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs a shell command line (sh -c), capturing stdout and stderr.
RunResult run_shell(const std::string& command_line);
// Runs the heatcover binary with the given arguments (each quoted for the shell).
RunResult run_heatcover(const std::vector<std::string>& args, const std::string& stdin_file = "");
// A fresh, empty temporary folder, removed at exit of the test program (kept when
// HEATCOVER_KEEP_TEST_FILES is set).
std::string temp_dir(const std::string& name);
std::string shell_quote(const std::string& s);
std::string read_file(const std::string& path);
bool file_exists(const std::string& path);
// Lists the files in dir (names only), sorted.
std::vector<std::string> list_dir(const std::string& dir);

// The message of the one-line usage error (Error, ExitCode::Usage) that call throws; a test
// failure and "" when call accepts, throws another code or a message of several lines.
std::string usage_error(const std::function<void()>& call);

}  // namespace heatcover::test
