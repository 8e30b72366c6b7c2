#include "RobustnessSupport.hpp"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace heatcover::test {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// FNV-1a over the file's bytes (enough to see a change; not a security hash).
std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned long long h = 1469598103934665603ULL;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ULL;
    }
  }
  return std::to_string(h);
}

std::vector<std::string> error_lines(const std::string& err) {
  std::vector<std::string> out;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("ERROR:", 0) == 0) out.push_back(line);
  return out;
}

}  // namespace

BoundedRun run_bounded(const std::vector<std::string>& args, const std::string& shell_prefix, int kill_after_s,
                       const std::string& binary) {
  std::string cmd = shell_prefix + " timeout -s KILL " + std::to_string(kill_after_s) + " " +
                    shell_quote(binary.empty() ? std::string(HEATCOVER_BIN) : binary);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  cmd += " </dev/null";
  BoundedRun b;
  b.kill_after_s = kill_after_s;
  b.r = run_shell(cmd);
  return b;
}

std::map<std::string, std::string> folder_state(const std::string& dir) {
  std::map<std::string, std::string> state;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); ++it) {
    const auto rel = fs::relative(it->path(), dir).string();
    if (it->is_directory(ec)) {
      state[rel + "/"] = "dir";
      continue;
    }
    state[rel] = std::to_string(it->file_size(ec)) + ":" + file_hash(it->path().string());
  }
  return state;
}

::testing::AssertionResult finished_cleanly(const BoundedRun& run) {
  if (run.timed_out())
    return ::testing::AssertionFailure() << "hung: killed after " << run.kill_after_s << " s; stderr: " << run.r.err;
  if (run.r.exit_code > 128 && run.r.exit_code != 130)
    return ::testing::AssertionFailure() << "ended by signal " << run.r.exit_code - 128 << "; stderr: " << run.r.err;
  for (const char* s : {"AddressSanitizer", "LeakSanitizer", "runtime error:", "UndefinedBehaviorSanitizer"})
    if (run.r.err.find(s) != std::string::npos)
      return ::testing::AssertionFailure() << "sanitizer report: " << run.r.err;
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult refused(const BoundedRun& run, int code, const std::vector<std::string>& words) {
  if (auto ok = finished_cleanly(run); !ok) return ok;
  if (run.r.exit_code != code)
    return ::testing::AssertionFailure() << "exit " << run.r.exit_code << ", expected " << code
                                         << "; stderr: " << run.r.err;
  const auto lines = error_lines(run.r.err);
  if (lines.size() != 1)
    return ::testing::AssertionFailure() << lines.size() << " ERROR lines, expected 1; stderr: " << run.r.err;
  const std::string l = lower(lines[0]);
  for (const auto& w : words)
    if (l.find(lower(w)) == std::string::npos)
      return ::testing::AssertionFailure() << "message lacks '" << w << "': " << lines[0];
  if (!run.r.out.empty() && code != 0)
    return ::testing::AssertionFailure() << "refused but wrote to stdout: " << run.r.out.substr(0, 200);
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult refused_without_trace(const std::string& dir, const std::vector<std::string>& args,
                                                 int code, const std::vector<std::string>& words) {
  const auto before = folder_state(dir);
  const BoundedRun run = run_bounded(args, "cd " + shell_quote(dir) + " &&");
  const auto after = folder_state(dir);
  if (auto ok = refused(run, code, words); !ok) return ok;
  if (before != after) {
    std::string diff;
    for (const auto& [k, v] : after)
      if (!before.count(k)) diff += " created " + k;
      else if (before.at(k) != v) diff += " changed " + k;
    for (const auto& [k, v] : before)
      if (!after.count(k)) diff += " removed " + k;
    return ::testing::AssertionFailure() << "files touched:" << diff;
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult succeeds(const std::vector<std::string>& args) {
  const BoundedRun run = run_bounded(args);
  if (auto ok = finished_cleanly(run); !ok) return ok;
  if (run.r.exit_code != 0)
    return ::testing::AssertionFailure() << "exit " << run.r.exit_code << "; stderr: " << run.r.err;
  return ::testing::AssertionSuccess();
}

bool command_has_option(const std::string& command, const std::string& option) {
  const RunResult r = run_heatcover({command, "--help"});
  return r.out.find(option) != std::string::npos || r.err.find(option) != std::string::npos;
}

std::string sample_image() { return std::string(HEATCOVER_SAMPLES) + "/haiti/rgbn.tif"; }
std::string sample_labels() { return std::string(HEATCOVER_SAMPLES) + "/haiti/labels.geojson"; }

}  // namespace heatcover::test
