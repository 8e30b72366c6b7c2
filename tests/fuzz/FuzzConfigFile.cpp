// libFuzzer target: --config-file contents go through the same option parser as the
// command line; any text must give a parsed set of options or heatcover::Error.
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/Error.hpp"
#include "pipeline/Cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/heatcover-fuzz-config-" + std::to_string(::getpid()) + ".ini";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  namespace po = boost::program_options;
  heatcover::cli::CommonOptions common;
  std::string endurance;
  int uavs = 0;
  po::options_description desc("fuzz");
  heatcover::cli::add_common_options(desc, common);
  desc.add_options()("endurance", po::value(&endurance))("uavs", po::value(&uavs));
  po::positional_options_description pos;
  std::string a0 = "fuzz", a1 = "--config-file", a2 = path;
  char* argv[] = {a0.data(), a1.data(), a2.data(), nullptr};
  try {
    heatcover::cli::parse("fuzz", 3, argv, desc, pos, common);
  } catch (const heatcover::Error&) {
  }
  return 0;
}
