#include "support/TestSupport.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"

namespace fs = std::filesystem;

namespace heatcover::test {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool file_exists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

std::vector<std::string> list_dir(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string temp_dir(const std::string& name) {
  static const std::string root = [] {
    std::string tmpl = (fs::temp_directory_path() / "heatcover-test-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) std::abort();
    static std::string keep = tmpl;
    // Forked children (gtest death tests, system()) must not remove the parent's folder.
    static const pid_t owner = ::getpid();
    std::atexit([] {
      if (::getpid() == owner && !std::getenv("HEATCOVER_KEEP_TEST_FILES")) {
        std::error_code ec;
        fs::remove_all(keep, ec);
      }
    });
    return tmpl;
  }();
  static unsigned counter = 0;
  fs::path p = fs::path(root) / (name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::create_directories(p);
  return p.string();
}

RunResult run_shell(const std::string& command_line) {
  const std::string dir = temp_dir("run");
  const std::string out = dir + "/stdout", err = dir + "/stderr";
  const std::string full = "( " + command_line + " ) >" + shell_quote(out) + " 2>" + shell_quote(err);
  const int status = std::system(full.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(out);
  r.err = read_file(err);
  fs::remove_all(dir);
  return r;
}

RunResult run_heatcover(const std::vector<std::string>& args, const std::string& stdin_file) {
  std::string cmd = shell_quote(HEATCOVER_BIN);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  if (!stdin_file.empty()) cmd += " <" + shell_quote(stdin_file);
  return run_shell(cmd);
}

std::string usage_error(const std::function<void()>& call) {
  try {
    call();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Usage) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

}  // namespace heatcover::test
