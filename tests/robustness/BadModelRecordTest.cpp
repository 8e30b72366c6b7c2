// Models from another version or for other bands; mission records that are not SQLite,
// read-only, or locked by another process.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "RobustnessSupport.hpp"
#include "support/HaitiFixture.hpp"

namespace fs = std::filesystem;
using namespace heatcover::test;

namespace {

class BadModel : public ::testing::Test {
 protected:
  // The sample's model, trained once per build (support/HaitiFixture.hpp).
  static void SetUpTestSuite() { shared_ = haiti().dir; }
  void SetUp() override {
    dir_ = temp_dir("bad-model");
    model_text_ = read_file(shared_ + "/model.yml");
    ASSERT_FALSE(model_text_.empty());
  }
  ::testing::AssertionResult refuses(const std::string& image, const std::string& model, int code,
                                     std::vector<std::string> words) {
    return refused_without_trace(dir_, {"classify", image, "--model", model, "-o", "heat.tif"}, code, words);
  }
  static inline std::string shared_;
  std::string dir_, model_text_;
};

TEST_F(BadModel, OtherVersion) {
  write_text(dir_ + "/v99.yml", std::regex_replace(model_text_, std::regex("\nversion: 2\n"), "\nversion: 99\n"));
  EXPECT_TRUE(refuses(sample_image(), "v99.yml", 4, {"v99.yml", "version 99"}));
  // Version 1 (an uncalibrated SVM, before probabilities): refused with what to do.
  write_text(dir_ + "/v1.yml", std::regex_replace(model_text_, std::regex("\nversion: 2\n"), "\nversion: 1\n"));
  EXPECT_TRUE(refuses(sample_image(), "v1.yml", 4, {"v1.yml", "version 1", "retrain"}));
}

TEST_F(BadModel, OtherBands) {
  ASSERT_EQ(run_shell("gdal_translate -q -b 1 " + shell_quote(sample_image()) + " " + shell_quote(dir_ + "/gray.tif")).exit_code, 0);
  EXPECT_TRUE(refuses("gray.tif", shared_ + "/model.yml", 4, {"gray.tif", "band"}));
}

TEST_F(BadModel, OtherDataType) {
  ASSERT_EQ(run_shell("gdal_translate -q -ot UInt16 " + shell_quote(sample_image()) + " " + shell_quote(dir_ + "/u16.tif")).exit_code, 0);
  const auto run = run_bounded({"classify", dir_ + "/u16.tif", "--model", shared_ + "/model.yml", "-o", dir_ + "/h.tif"});
  ASSERT_TRUE(finished_cleanly(run));
  // Either refused with a reason or accepted (values rescaled); never a crash or silence.
  if (run.r.exit_code != 0) {
    EXPECT_EQ(run.r.exit_code, 4) << run.r.err;
  }
}

TEST_F(BadModel, NotAModel) {
  write_text(dir_ + "/junk.yml", std::string("\x89PNG\r\n\x1a\n") + std::string(500, '\x03'));
  EXPECT_TRUE(refuses(sample_image(), "junk.yml", 4, {"junk.yml"}));
  write_text(dir_ + "/other.json", "{\"format\":\"something else\",\"version\":1}\n");
  EXPECT_TRUE(refuses(sample_image(), "other.json", 4, {"other.json", "not a heatcover"}));
  EXPECT_TRUE(refuses(sample_image(), "none.yml", 3, {"none.yml"}));
}

TEST_F(BadModel, TruncatedModel) {
  write_text(dir_ + "/half.yml", model_text_.substr(0, model_text_.size() / 2));
  EXPECT_TRUE(refuses(sample_image(), "half.yml", 4, {"half.yml"}));
}

// --- mission records --------------------------------------------------------------------

class BadRecord : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shared_ = temp_dir("record");
    make_good_heat(shared_ + "/heat.tif");
    // Any routes do: a fixed, short search instead of the default 2 s.
    const auto r = run_bounded({"plan", "-q", shared_ + "/heat.tif", "-o", shared_ + "/routes.geojson",
                                "--endurance", "2km", "--uavs", "2", "--iterations", "100"});
    ASSERT_EQ(r.r.exit_code, 0) << r.r.err;
  }
  void SetUp() override { dir_ = temp_dir("bad-record"); }
  std::vector<std::string> add_to(const std::string& record) const {
    return {"missions", record, "--add", shared_ + "/routes.geojson", "--heat", shared_ + "/heat.tif"};
  }
  std::string make_record(const std::string& name) {
    const std::string p = dir_ + "/" + name;
    const auto r = run_bounded(add_to(p));
    EXPECT_EQ(r.r.exit_code, 0) << r.r.err;
    return p;
  }
  static inline std::string shared_;
  std::string dir_;
};

TEST_F(BadRecord, NotSqlite) {
  write_text(dir_ + "/notes.sqlite", "mission log, written by hand\n");
  EXPECT_TRUE(refused_without_trace(dir_, add_to("notes.sqlite"), 4, {"notes.sqlite", "not a heatcover mission record"}));
  EXPECT_TRUE(refused_without_trace(dir_, {"missions", "notes.sqlite"}, 4, {"notes.sqlite"}));
}

TEST_F(BadRecord, SqliteButNotARecord) {
  ASSERT_EQ(run_shell("sqlite3 " + shell_quote(dir_ + "/other.sqlite") + " 'CREATE TABLE t(x); INSERT INTO t VALUES (1);'").exit_code, 0);
  EXPECT_TRUE(refused_without_trace(dir_, add_to("other.sqlite"), 4, {"other.sqlite", "not a heatcover mission record"}));
  EXPECT_TRUE(refused_without_trace(dir_, {"missions", "other.sqlite"}, 4, {"other.sqlite"}));
}

TEST_F(BadRecord, ReadOnly) {
  const std::string rec = make_record("ro.sqlite");
  fs::permissions(rec, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  // root ignores permission bits: run as nobody (setpriv) so that the file really is read-only.
  std::string prefix = "cd " + shell_quote(dir_) + " &&";
  std::string binary;  // the binary under test
  if (::geteuid() == 0) {
    for (fs::path p = dir_; p != p.root_path(); p = p.parent_path()) {
      if (p == fs::temp_directory_path()) break;
      fs::permissions(p, fs::perms::others_read | fs::perms::others_exec, fs::perm_options::add);
    }
    prefix += " setpriv --reuid=65534 --regid=65534 --clear-groups";
    // nobody may not reach the build folder (a checkout in a mode-700 folder): run a copy
    // of the binary from the test's own folder, which the loop above opened.
    binary = dir_ + "/heatcover";
    fs::copy_file(HEATCOVER_BIN, binary, fs::copy_options::overwrite_existing);
  }
  const auto before = folder_state(dir_);
  const auto run = run_bounded(add_to("ro.sqlite"), prefix, kHangTimeoutS, binary);
  EXPECT_TRUE(refused(run, 7, {"ro.sqlite", "read-only"}));
  EXPECT_EQ(before, folder_state(dir_));
  // Listing a read-only record works.
  const auto list = run_bounded({"missions", "ro.sqlite"}, prefix, kHangTimeoutS, binary);
  EXPECT_EQ(list.r.exit_code, 0) << list.r.err;
}

TEST_F(BadRecord, LockedByAnotherProcess) {
  const std::string rec = make_record("locked.sqlite");
  // The sqlite3 client holds an exclusive lock while its `.shell` command waits for a
  // release file; the test waits until the lock is really held (a busy machine may start
  // sqlite3 late), never a fixed time, and releases it by creating the file (the client
  // gives up by itself after 300 s if the test stops early).
  const std::string release = dir_ + "/../release-lock";
  ASSERT_EQ(run_shell("sqlite3 " + shell_quote(rec) + " 'BEGIN EXCLUSIVE;' 'SELECT count(*) FROM mission;' " +
                      shell_quote(".shell for i in $(seq 1 6000); do [ -e " + release + " ] && break; sleep 0.05; done") +
                      " >/dev/null 2>&1 &").exit_code, 0);
  const RunResult held = run_shell("for i in $(seq 1 1200); do sqlite3 " + shell_quote(rec) +
                                   " 'BEGIN IMMEDIATE; ROLLBACK;' 2>&1 | grep -q locked && exit 0; sleep 0.1; done; exit 1");
  ASSERT_EQ(held.exit_code, 0) << "the sqlite3 client never took the lock";
  const auto before = read_file(rec);
  // Both commands wait for the lock (5 s by default); GDAL's SQLITE_BUSY_TIMEOUT shortens
  // the wait, and the message says how long it was: the option reaches both the write
  // (GDAL) and the read (SQLite C API) paths.
  const std::string in_dir = "cd " + shell_quote(dir_) + " && SQLITE_BUSY_TIMEOUT=300";
  const auto add = run_bounded(add_to("locked.sqlite"), in_dir);
  EXPECT_TRUE(refused(add, 7, {"locked.sqlite", "locked", "waited 300 ms"}));
  const auto list = run_bounded({"missions", "locked.sqlite"}, in_dir);
  EXPECT_TRUE(refused(list, 3, {"locked.sqlite", "locked", "waited 300 ms"}));
  write_text(release, "");
  const RunResult freed = run_shell("for i in $(seq 1 1200); do sqlite3 " + shell_quote(rec) +
                                    " 'BEGIN IMMEDIATE; ROLLBACK;' >/dev/null 2>&1 && exit 0; sleep 0.1; done; exit 1");
  ASSERT_EQ(freed.exit_code, 0) << "the lock was not released";
  EXPECT_EQ(before, read_file(rec));
  // After the lock is gone the record takes the mission.
  EXPECT_EQ(run_bounded(add_to(rec)).r.exit_code, 0);
  EXPECT_EQ(run_shell("sqlite3 " + shell_quote(rec) + " 'SELECT count(*) FROM mission'").out, "2\n");
}

TEST_F(BadRecord, RecordIsADirectory) {
  fs::create_directories(dir_ + "/rec.sqlite");
  EXPECT_TRUE(refused_without_trace(dir_, add_to("rec.sqlite"), 7, {"rec.sqlite", "directory"}));
}

// A bad --record is refused before any work: no routes file, no run folder.
TEST_F(BadRecord, PlanAndRunCheckTheRecordFirst) {
  write_text(dir_ + "/notes.sqlite", "mission log, written by hand\n");
  EXPECT_TRUE(refused_without_trace(dir_, {"plan", shared_ + "/heat.tif", "-o", "routes.geojson", "--endurance", "2km",
                                           "--record", "notes.sqlite"},
                                    4, {"notes.sqlite", "not a heatcover mission record"}));
  EXPECT_TRUE(refused_without_trace(dir_, {"run", sample_image(), "--labels", sample_labels(), "-o", "out",
                                           "--endurance", "2km", "--record", "notes.sqlite"},
                                    4, {"notes.sqlite", "not a heatcover mission record"}));
  // The run folder's own record is checked first too.
  fs::create_directories(dir_ + "/out");
  write_text(dir_ + "/out/mission.gpkg", "not a record\n");
  EXPECT_TRUE(refused_without_trace(dir_, {"run", sample_image(), "--labels", sample_labels(), "-o", "out",
                                           "--endurance", "2km"},
                                    4, {"mission.gpkg", "not a heatcover mission record"}));
}

TEST_F(BadRecord, RoutesFileBroken) {
  write_text(dir_ + "/routes.geojson", "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\"");
  EXPECT_TRUE(refused_without_trace(dir_, {"missions", "rec.sqlite", "--add", "routes.geojson"}, 3, {"routes.geojson"}));
  EXPECT_TRUE(refused_without_trace(dir_, {"export", "routes.geojson", "-o", "out.kml"}, 3, {"routes.geojson"}));
}

}  // namespace
