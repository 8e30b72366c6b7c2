#pragma once
// The Swellendam sample (samples/swellendam) classified once per build of heatcover: the
// two runs of `classify` over the features of its three label layers (hand-drawn polygons,
// OSM roads, OSM buildings) with split = train and with split = test, through its class map
// and heat profile. The CTest fixture `swellendam` (fixture.swellendam) makes them before
// the tests that read them (heatcover_add_gtest(... FIXTURES swellendam)); run directly, a
// test program makes them itself. Stamped and locked as the Haiti fixture
// (HaitiFixture.hpp: make_fixture_once).
#include <string>

namespace heatcover::test {

struct SwellendamSplit {
  int exit_code = -1;  // classify's exit status
  std::string err;     // and what it printed on stderr
  std::string heat;    // -o
  std::string cells;   // --classes-out (GeoPackage, layer `classes`)
};

struct SwellendamFixture {
  std::string dir;  // read-only for tests
  SwellendamSplit train, test;
};

const SwellendamFixture& swellendam();

}  // namespace heatcover::test
