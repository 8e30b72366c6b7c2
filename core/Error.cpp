#include "core/Error.hpp"

#include <algorithm>

#include "core/ErrorContext.hpp"

namespace heatcover {
namespace {
// Length of the valid UTF-8 sequence at s[i], 0 when it is not one.
size_t utf8_length(const std::string& s, size_t i) {
  const auto b = static_cast<unsigned char>(s[i]);
  const size_t n = b >= 0xC2 && b <= 0xDF ? 2 : b >= 0xE0 && b <= 0xEF ? 3 : b >= 0xF0 && b <= 0xF4 ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
  return n;
}

// Messages must stay on one readable line whatever a library or an input file put in them:
// line breaks become spaces, other control bytes and broken UTF-8 (a binary file quoted in
// a parse error) become '?', and a message longer than max_bytes is cut with "...".
std::string one_line(const std::string& s, size_t max_bytes = 1000) {
  std::string out;
  out.reserve(std::min(s.size(), max_bytes + 3));
  for (size_t i = 0; i < s.size() && out.size() < max_bytes;) {
    const auto b = static_cast<unsigned char>(s[i]);
    if (b == '\n' || b == '\r' || b == '\t') {
      out += ' ';
      ++i;
    } else if (b < 0x20 || b == 0x7F) {
      out += '?';
      ++i;
    } else if (b < 0x80) {
      out += char(b);
      ++i;
    } else if (const size_t n = utf8_length(s, i)) {
      out.append(s, i, n);
      i += n;
    } else {
      out += '?';
      ++i;
    }
  }
  if (out.size() >= max_bytes && out.size() < s.size()) out += "...";
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}
std::string compose(const std::string& stage, const std::string& path, const std::string& msg) {
  std::string out = stage.empty() ? std::string("heatcover") : stage;
  if (!path.empty()) out += ": " + one_line(path);
  out += ": " + one_line(msg, 400);
  return out;
}
}  // namespace

Error::Error(ExitCode code, std::string stage, std::string path, std::string message)
    : std::runtime_error(compose(stage, path, message)),
      code_(code),
      stage_(std::move(stage)),
      path_(std::move(path)),
      message_(one_line(message, 400)) {}

void fail(ExitCode code, const std::string& path, const std::string& message) {
  throw Error(code, current_stage(), path, message);
}

void fail_here(ExitCode code, const std::string& message) {
  throw Error(code, current_stage(), current_path(), message);
}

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
