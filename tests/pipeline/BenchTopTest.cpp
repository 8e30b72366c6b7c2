// `heatcover bench top` through the real binary: the table, the per-set summary, and the
// -o JSON routes recomputed by an independent checker (tests/pipeline/BenchTopCheck.py);
// bad inputs give the documented exit codes and leave no output.
#include <gtest/gtest.h>

#include <fstream>

#include "support/TestSupport.hpp"

using heatcover::test::file_exists;
using heatcover::test::run_heatcover;
using heatcover::test::run_shell;
using heatcover::test::shell_quote;

namespace {
const std::string kTop = std::string(HEATCOVER_TEST_DATA) + "/top/";
const std::string kChecker = std::string(HEATCOVER_SOURCE_DIR) + "/tests/pipeline/BenchTopCheck.py";
}  // namespace

TEST(BenchTop, JsonRoutesPassTheIndependentChecker) {
  const std::string dir = heatcover::test::temp_dir("bench_top");
  const std::string json = dir + "/top.json";
  const auto r = run_heatcover({"bench", "top", kTop, "--bks", kTop + "bks.csv", "--iterations", "400",
                                "-o", json, "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // One row per instance and a summary per set.
  for (const char* name : {"| p2.2.j |", "| p4.4.e |", "| p5.3.k |", "| p2 |", "| p4 |", "| p5 |", "| all |"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name << "\n" << r.out;
  ASSERT_TRUE(file_exists(json));
  const auto check = run_shell("python3 " + shell_quote(kChecker) + " " + shell_quote(json));
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_NE(check.out.find("p5.3.k score"), std::string::npos) << check.out;
  // The reachable-bound instance reaches its bound (183) even with a fixed iteration count.
  EXPECT_NE(check.out.find("p4.4.e score 183 "), std::string::npos) << check.out;
}

TEST(BenchTop, FixedIterationsAreReproducible) {
  const auto a = run_heatcover({"bench", "top", kTop + "p5.3.k.txt", "--iterations", "200", "--seed", "4", "-q"});
  const auto b = run_heatcover({"bench", "top", kTop + "p5.3.k.txt", "--iterations", "200", "--seed", "4", "-q"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  // Same score column (times differ).
  auto score = [](const std::string& out) {
    const auto p = out.find("| p5.3.k |");
    std::string line = out.substr(p, out.find('\n', p) - p);
    int bars = 0;
    size_t i = 0;
    for (; i < line.size() && bars < 4; ++i) bars += line[i] == '|';
    return line.substr(i, line.find('|', i) - i);
  };
  EXPECT_EQ(score(a.out), score(b.out));
}

TEST(BenchTop, BadInputs) {
  const std::string dir = heatcover::test::temp_dir("bench_top_bad");
  auto missing = run_heatcover({"bench", "top", dir + "/nothing.txt"});
  EXPECT_EQ(missing.exit_code, 3) << missing.err;
  EXPECT_NE(missing.err.find("nothing.txt"), std::string::npos) << missing.err;

  {
    std::ofstream f(dir + "/p9.2.a.txt");
    f << "n 3\nm 2\ntmax 5\n0 0 0\n1 1\n2 2 0\n";
  }
  const std::string json = dir + "/out.json";
  auto bad = run_heatcover({"bench", "top", dir + "/p9.2.a.txt", "-o", json});
  EXPECT_EQ(bad.exit_code, 4) << bad.err;
  EXPECT_NE(bad.err.find("line 5"), std::string::npos) << bad.err;
  EXPECT_FALSE(file_exists(json));

  auto empty_dir = run_heatcover({"bench", "top", dir + "/"});
  EXPECT_NE(empty_dir.exit_code, 0);

  auto usage = run_heatcover({"bench", "top"});
  EXPECT_EQ(usage.exit_code, 2) << usage.err;
  for (const char* threads : {"0", "abc", "-3"}) {
    auto t = run_heatcover({"bench", "top", kTop + "p2.2.j.txt", "--iterations", "10", "--threads", threads});
    EXPECT_EQ(t.exit_code, 2) << t.err;
    EXPECT_NE(t.err.find("--threads"), std::string::npos) << t.err;
  }

  // An existing -o target is not replaced without --overwrite.
  { std::ofstream f(json); f << "keep"; }
  auto exists = run_heatcover({"bench", "top", kTop + "p2.2.j.txt", "--iterations", "10", "-o", json});
  EXPECT_EQ(exists.exit_code, 7) << exists.err;
  EXPECT_EQ(heatcover::test::read_file(json), "keep");
}

// --distances truncated: p5.3.e reaches its listed best-known score 110 (95 is its optimum
// with Euclidean lengths), the checker accepts the routes under the run's convention and
// rejects them as Euclidean routes (one is 8.33 long against tmax 8.3).
TEST(BenchTop, TruncatedDistancesMatchTheBestKnownConvention) {
  const std::string dir = heatcover::test::temp_dir("bench_top_truncated");
  const std::string json = dir + "/top.json";
  const auto r = run_heatcover({"bench", "top", kTop + "p5.3.e.txt", "--distances", "truncated", "--iterations",
                                "2000", "-o", json, "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Distances: truncated"), std::string::npos) << r.out;
  const auto check = run_shell("python3 " + shell_quote(kChecker) + " " + shell_quote(json));
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_NE(check.out.find("p5.3.e score 110 "), std::string::npos) << check.out;
  // The same routes read as Euclidean ones overrun tmax.
  std::string doc = heatcover::test::read_file(json);
  const auto at = doc.find("\"truncated\"");
  ASSERT_NE(at, std::string::npos) << doc;
  doc.replace(at, 11, "\"euclidean\"");
  { std::ofstream f(json); f << doc; }
  const auto euclid = run_shell("python3 " + shell_quote(kChecker) + " " + shell_quote(json));
  EXPECT_EQ(euclid.exit_code, 1) << euclid.out;
  EXPECT_NE(euclid.out.find("> tmax"), std::string::npos) << euclid.out;

  const auto plain = run_heatcover({"bench", "top", kTop + "p5.3.e.txt", "--iterations", "2000", "-q"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_NE(plain.out.find("| p5.3.e | 3 | 8.3 | 95 |"), std::string::npos) << plain.out;
  EXPECT_NE(plain.out.find("Distances: Euclidean"), std::string::npos) << plain.out;

  const auto bad = run_heatcover({"bench", "top", kTop + "p5.3.e.txt", "--iterations", "10", "--distances", "rounded"});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--distances"), std::string::npos) << bad.err;
}

// --json FILE, the old name of -o, still writes the file, with a warning naming -o; given
// together with -o it is refused. --help lists -o only.
TEST(BenchTop, OldJsonSpellingWarnsAndStillWrites) {
  const std::string dir = heatcover::test::temp_dir("bench_top_json_alias");
  const std::string json = dir + "/old.json";
  const auto r = run_heatcover({"bench", "top", kTop + "p2.2.j.txt", "--iterations", "10", "--json", json});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(file_exists(json));
  EXPECT_NE(r.err.find("--json FILE is deprecated"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("-o FILE"), std::string::npos) << r.err;
  const auto both = run_heatcover(
      {"bench", "top", kTop + "p2.2.j.txt", "--iterations", "10", "--json", dir + "/a.json", "-o", dir + "/b.json"});
  EXPECT_EQ(both.exit_code, 2) << both.err;
  EXPECT_FALSE(file_exists(dir + "/a.json"));
  EXPECT_FALSE(file_exists(dir + "/b.json"));
  const auto help = run_heatcover({"bench", "top", "--help"});
  ASSERT_EQ(help.exit_code, 0);
  EXPECT_EQ(help.out.find("--json"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("-o [ --output ]"), std::string::npos) << help.out;
}
