// heatcover missions through the real binary: --add twice gives two missions, the list and
// --show agree with the record, sqlite3 sees the same, bad inputs fail cleanly.
#include <cpl_json.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "support/Exports.hpp"
#include "export/Sha256.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using test::run_heatcover;

namespace {

class MissionsCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::temp_dir("missions-cli");
    test::write_sample_inputs(dir, 2);
    record = dir + "/mission.sqlite";
  }
  std::string dir, record;
};

TEST_F(MissionsCommandTest, AddListShow) {
  auto r = run_heatcover({"missions", record, "--add", dir + "/routes.geojson", "--heat", dir + "/heat.tif"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "1\n");
  r = run_heatcover({"missions", record, "--add", dir + "/routes.geojson", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "2\n");

  r = run_heatcover({"missions", record});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("svrec"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 3) << r.out;  // header + 2 missions

  r = run_heatcover({"missions", record, "--show", "1", "--waypoints"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  CPLJSONDocument doc;
  ASSERT_TRUE(doc.LoadMemory(r.out)) << r.out;
  const CPLJSONObject root = doc.GetRoot();
  EXPECT_EQ(root.GetInteger("id"), 1);
  EXPECT_EQ(root.GetArray("uavs").Size(), 2);
  EXPECT_EQ(root.GetArray("inputs").Size(), 2);
  EXPECT_EQ(root.GetArray("inputs")[0].GetString("sha256"), out::sha256_file(dir + "/routes.geojson"));
  EXPECT_EQ(root.GetArray("command_line")[1].ToString(), "missions");
  double sum = 0;
  for (const auto& u : root.GetArray("uavs"))
    for (const auto& w : u.GetArray("waypoints")) sum += w.GetDouble("reward");
  EXPECT_NEAR(sum, root.GetDouble("total_reward"), 1e-9);
  EXPECT_GT(root.GetInteger("cell_count"), 0);

  r = run_heatcover({"missions", record, "--json"});
  ASSERT_EQ(r.exit_code, 0);
  ASSERT_TRUE(doc.LoadMemory(r.out));
  EXPECT_EQ(doc.GetRoot().ToArray().Size(), 2);

  const auto s = test::run_shell("sqlite3 " + test::shell_quote(record) +
                                 " 'SELECT COUNT(*), SUM(cell_count > 0) FROM mission'");
  EXPECT_EQ(s.out, "2|1\n");
  std::string log;
  EXPECT_EQ(test::check_outputs(record, &log), 0) << log;
}

TEST_F(MissionsCommandTest, BadInputs) {
  auto r = run_heatcover({"missions", dir + "/none.sqlite"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("none.sqlite"), std::string::npos);
  ASSERT_EQ(run_heatcover({"missions", record, "--add", dir + "/routes.geojson"}).exit_code, 0);
  r = run_heatcover({"missions", record, "--show", "42"});
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.err.find("42"), std::string::npos);
  r = run_heatcover({"missions", dir + "/heat.tif"});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  r = run_heatcover({"missions", dir + "/heat.tif", "--add", dir + "/routes.geojson"});
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("heat.tif"), std::string::npos);
}

}  // namespace

// RECORD is positional; the old `missions --record FILE` still reads FILE, with a warning
// (everywhere else --record FILE appends a mission to FILE).
TEST_F(MissionsCommandTest, RecordOptionIsADeprecatedSpellingOfTheRecord) {
  ASSERT_EQ(run_heatcover({"missions", record, "--add", dir + "/routes.geojson", "-q"}).exit_code, 0);
  const auto positional = run_heatcover({"missions", record, "--json"});
  ASSERT_EQ(positional.exit_code, 0) << positional.err;
  EXPECT_EQ(positional.err.find("deprecated"), std::string::npos) << positional.err;
  const auto old = run_heatcover({"missions", "--record", record, "--json"});
  ASSERT_EQ(old.exit_code, 0) << old.err;
  EXPECT_EQ(old.out, positional.out);
  EXPECT_NE(old.err.find("missions: warning: --record FILE is deprecated here"), std::string::npos) << old.err;
  const auto quiet = run_heatcover({"missions", "--record=" + record, "--json", "-q"});
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.out, positional.out);
  EXPECT_TRUE(quiet.err.empty()) << quiet.err;
}
