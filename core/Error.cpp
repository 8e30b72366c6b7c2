#include "core/Error.hpp"

#include <algorithm>

namespace heatcover {
namespace {
// Messages must stay on one line whatever a library put in them.
std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}
std::string compose(const std::string& stage, const std::string& path, const std::string& msg) {
  std::string out = stage.empty() ? std::string("heatcover") : stage;
  if (!path.empty()) out += ": " + path;
  out += ": " + msg;
  return one_line(out);
}
}  // namespace

Error::Error(ExitCode code, std::string stage, std::string path, std::string message)
    : std::runtime_error(compose(stage, path, message)),
      code_(code),
      stage_(std::move(stage)),
      path_(std::move(path)),
      message_(one_line(std::move(message))) {}

void fail(ExitCode code, const std::string& stage, const std::string& path,
          const std::string& message) {
  throw Error(code, stage, path, message);
}

const char* exit_code_name(ExitCode code) {
  switch (code) {
    case ExitCode::Ok: return "ok";
    case ExitCode::Internal: return "internal";
    case ExitCode::Usage: return "usage";
    case ExitCode::Input: return "input";
    case ExitCode::Data: return "data";
    case ExitCode::Crs: return "crs";
    case ExitCode::Infeasible: return "infeasible";
    case ExitCode::Output: return "output";
    case ExitCode::Interrupted: return "interrupted";
  }
  return "unknown";
}

}  // namespace heatcover
