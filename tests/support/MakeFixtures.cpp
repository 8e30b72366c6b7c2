// The CTest fixtures (FIXTURES_SETUP): `heatcover_make_fixtures haiti` makes the shared
// Haiti files of support/HaitiFixture.hpp (`... haiti-run`: the run folder made with them),
// `... swellendam` the Swellendam runs of
// support/SwellendamFixture.hpp, before the tests that need them start.
#include <cstdio>
#include <string>

#include "support/HaitiFixture.hpp"
#include "support/SwellendamFixture.hpp"

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "haiti";
  if (which == "haiti") {
    std::printf("Haiti fixture ready in %s\n", heatcover::test::haiti().dir.c_str());
  } else if (which == "haiti-run") {
    std::printf("Haiti run fixture ready in %s\n", heatcover::test::haiti_run_dir().c_str());
  } else if (which == "swellendam") {
    const auto& f = heatcover::test::swellendam();
    std::printf("Swellendam fixture ready in %s (classify exit %d on train, %d on test)\n", f.dir.c_str(),
                f.train.exit_code, f.test.exit_code);
  } else {
    std::fprintf(stderr, "usage: heatcover_make_fixtures [haiti|haiti-run|swellendam]\n");
    return 2;
  }
  return 0;
}
