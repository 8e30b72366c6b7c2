// The CTest fixture `haiti` (FIXTURES_SETUP): makes the shared Haiti files of
// support/HaitiFixture.hpp before the tests that need them start.
#include <cstdio>

#include "support/HaitiFixture.hpp"

int main() {
  const auto& f = heatcover::test::haiti();
  std::printf("Haiti fixture ready in %s\n", f.dir.c_str());
  return 0;
}
