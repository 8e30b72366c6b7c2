#pragma once
// Command-line conventions shared by every subcommand (GDAL-style): -q, --progress,
// --overwrite, -of, -co, --config KEY VALUE, --config-file FILE (INI with the same names
// as the long options), --help. Each command declares its own options on top.
#include <boost/program_options.hpp>

#include <functional>
#include <string>
#include <vector>

#include "core/Progress.hpp"

namespace heatcover::cli {

namespace po = boost::program_options;

struct CommonOptions {
  bool quiet = false;
  bool verbose = false;                      // -v: debug lines on stderr (threads used, ...)
  bool progress = false;
  bool overwrite = false;
  std::string output_format;                 // -of
  std::vector<std::string> creation_options;  // -co NAME=VALUE
  std::vector<std::string> config;            // --config KEY=VALUE (or KEY VALUE)
  std::string config_file;
};

// A parsed command line for one subcommand.
struct ParsedArgs {
  po::variables_map vm;
  CommonOptions common;
  bool help = false;
};

// Declares the common options into desc, bound to common.
void add_common_options(po::options_description& desc, CommonOptions& common);

// Parses argv (argv[0] = the subcommand name) against desc and positional; reads
// --config-file; applies -q / --config. Throws Error(Usage) on any problem.
// GDAL-style single-dash long options (-of, -co, -t_srs) are accepted.
ParsedArgs parse(const std::string& command, int argc, char** argv, po::options_description& desc,
                 const po::positional_options_description& positional, CommonOptions& common);

// The progress callback for this invocation: GDAL's "0...10...20" on stderr when stderr
// is a terminal or --progress was given, unless -q.
ProgressFn make_progress(const CommonOptions& common);

// Prints "Usage: heatcover <command> <synopsis>" and the option table to stdout.
void print_help(const std::string& command, const std::string& synopsis,
                const std::string& description, const po::options_description& desc);

// The full command line, for the mission record.
const std::vector<std::string>& command_line();
void set_command_line(int argc, char** argv);

}  // namespace heatcover::cli
