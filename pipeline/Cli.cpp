#include "pipeline/Cli.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Threads.hpp"
#include "geo/Gdal.hpp"

namespace heatcover::cli {
namespace {

std::vector<std::string> g_command_line;

// GDAL's progress look ("0...10...20...") but on stderr, never stdout.
class TermProgress {
 public:
  bool operator()(double fraction, const std::string&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const int target = static_cast<int>(std::floor(fraction * 40 + 1e-9));
    while (last_ < target && last_ < 40) {
      ++last_;
      if (last_ % 4 == 0)
        std::fprintf(stderr, "%d", last_ / 4 * 10);
      else
        std::fputc('.', stderr);
    }
    if (last_ >= 40 && !done_) {
      std::fputs(" - done.\n", stderr);
      done_ = true;
    }
    std::fflush(stderr);
    return true;
  }

 private:
  std::mutex mutex_;
  int last_ = -1;
  bool done_ = false;
};

// "--config KEY VALUE" (GDAL's form) becomes "--config KEY=VALUE" for Boost.
std::vector<std::string> normalise_args(int argc, char** argv) {
  std::vector<std::string> out;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if ((a == "--config") && i + 2 < argc + 0 && std::string(argv[i + 1]).find('=') == std::string::npos) {
      out.push_back(a);
      out.push_back(std::string(argv[i + 1]) + "=" + argv[i + 2]);
      i += 2;
      continue;
    }
    out.push_back(a);
  }
  return out;
}

// Boost 1.74's error_with_option_name::what() loops forever when a value contains one of
// its own placeholders ("%canonical_option%", found by fuzzing), so the message is built
// here from the option name and the error type instead.
std::string describe_option_error(const po::error_with_option_name& e) {
  std::string name = e.get_option_name();
  for (auto& ch : name)
    if (ch == '%') ch = '?';
  if (name.rfind("-", 0) != 0 && !name.empty()) name = "--" + name;
  const char* what = "invalid option";
  if (dynamic_cast<const po::unknown_option*>(&e)) what = "unknown option";
  else if (dynamic_cast<const po::invalid_option_value*>(&e)) what = "invalid value for option";
  else if (dynamic_cast<const po::ambiguous_option*>(&e)) what = "ambiguous option";
  else if (dynamic_cast<const po::multiple_occurrences*>(&e)) what = "option given more than once";
  else if (dynamic_cast<const po::required_option*>(&e)) what = "missing required option";
  else if (dynamic_cast<const po::invalid_command_line_syntax*>(&e)) what = "missing or malformed value for option";
  else if (dynamic_cast<const po::invalid_config_file_syntax*>(&e)) what = "bad config file line near option";
  else if (dynamic_cast<const po::multiple_values*>(&e)) what = "too many values for option";
  else if (dynamic_cast<const po::validation_error*>(&e)) what = "invalid value for option";
  return std::string(what) + (name.empty() ? "" : " " + name);
}

}  // namespace

void add_common_options(po::options_description& desc, CommonOptions& c) {
  desc.add_options()
      ("help,h", "show this help")
      ("quiet,q", po::bool_switch(&c.quiet), "no progress or log messages on stderr")
      ("verbose,v", po::bool_switch(&c.verbose), "more log messages on stderr (e.g. the number of threads used)")
      ("progress", po::bool_switch(&c.progress), "draw progress on stderr even when it is not a terminal")
      ("overwrite", po::bool_switch(&c.overwrite), "replace existing output files")
      ("of", po::value(&c.output_format), "output format (GDAL/OGR driver short name, or an extension)")
      ("co", po::value(&c.creation_options)->composing(), "creation option NAME=VALUE for the output driver (repeatable)")
      ("config", po::value(&c.config)->composing(), "GDAL configuration option KEY=VALUE or KEY VALUE (repeatable)")
      ("config-file", po::value(&c.config_file), "INI file with the same option names as the long options");
}

ParsedArgs parse(const std::string& command, int argc, char** argv, po::options_description& desc,
                 const po::positional_options_description& positional, CommonOptions& common) {
  ParsedArgs out;
  const std::vector<std::string> args = normalise_args(argc, argv);
  try {
    namespace cls = po::command_line_style;
    const int style = (cls::unix_style | cls::allow_long_disguise) & ~cls::allow_guessing;
    po::store(po::command_line_parser(args).options(desc).positional(positional).style(style).run(),
              out.vm);
    // --config-file values come after the command line, which takes precedence.
    auto it = out.vm.find("config-file");
    if (it != out.vm.end()) {
      const std::string file = it->second.as<std::string>();
      std::ifstream in(file);
      if (!in) fail(ExitCode::Input, command, file, "cannot open config file");
      po::store(po::parse_config_file(in, desc, false), out.vm);
    }
    out.help = out.vm.count("help") > 0;
    if (!out.help) po::notify(out.vm);
  } catch (const po::error_with_option_name& e) {
    fail(ExitCode::Usage, command, "", describe_option_error(e) + " (see heatcover " + command + " --help)");
  } catch (const po::error& e) {
    fail(ExitCode::Usage, command, "", std::string(e.what()) + " (see heatcover " + command + " --help)");
  }
  if (out.help) return out;
  common.quiet = out.vm.count("quiet") && out.vm["quiet"].as<bool>();
  common.verbose = out.vm.count("verbose") && out.vm["verbose"].as<bool>();
  set_log_level(common.quiet ? LogLevel::Quiet : common.verbose ? LogLevel::Debug : LogLevel::Info);
  geo::init_gdal();
  for (const auto& kv : common.config) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      fail(ExitCode::Usage, command, "", "--config expects KEY=VALUE or KEY VALUE, got '" + kv + "'");
    CPLSetConfigOption(kv.substr(0, eq).c_str(), kv.substr(eq + 1).c_str());
  }
  // The default of --threads follows GDAL_NUM_THREADS (--config or environment).
  set_gdal_num_threads(CPLGetConfigOption("GDAL_NUM_THREADS", ""));
  out.common = common;
  return out;
}

ProgressFn make_progress(const CommonOptions& common) {
  if (common.quiet || !(common.progress || ::isatty(STDERR_FILENO))) return no_progress();
  auto p = std::make_shared<TermProgress>();
  return [p](double f, const std::string& m) { return (*p)(f, m); };
}

void print_help(const std::string& command, const std::string& synopsis,
                const std::string& description, const po::options_description& desc) {
  std::cout << "Usage: heatcover " << command << " " << synopsis << "\n\n"
            << description << "\n\n"
            << desc << "\n";
}

const std::vector<std::string>& command_line() { return g_command_line; }
void set_command_line(int argc, char** argv) {
  g_command_line.assign(argv, argv + argc);
}

}  // namespace heatcover::cli
