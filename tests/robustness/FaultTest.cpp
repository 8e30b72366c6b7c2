// Faults a field laptop meets: a disk that fills up (every writing command at several fill
// levels: either whole outputs and exit 0, or exit 7 with a one-line "disk is full" naming
// the file and nothing new left), many processes appending to one mission record while a
// reader polls it, and SIGTERM/SIGINT at several points of `run`.
// Where the test runs as root it mounts a small tmpfs (a real ENOSPC); elsewhere a file-size
// limit (prlimit --fsize, EFBIG, with SIGXFSZ ignored) stands in for the full disk.
#include <gtest/gtest.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <fcntl.h>

#include <filesystem>
#include <functional>
#include <map>
#include <sstream>

#include "RobustnessSupport.hpp"
#include "support/HaitiFixture.hpp"

namespace fs = std::filesystem;
using namespace heatcover::test;

namespace {

// A folder whose free space a test sets: a tmpfs when it can mount one, else a folder with a
// per-file size limit.
class SmallDisk {
 public:
  explicit SmallDisk(const std::string& name, int size_mb = 8) : dir_(temp_dir(name) + "/disk") {
    fs::create_directories(dir_);
    if (::geteuid() == 0)
      tmpfs_ = run_shell("mount -t tmpfs -o size=" + std::to_string(size_mb) + "m tmpfs " + shell_quote(dir_) +
                         " 2>/dev/null").exit_code == 0;
  }
  ~SmallDisk() {
    if (tmpfs_) run_shell("umount " + shell_quote(dir_) + " 2>/dev/null");
  }
  const std::string& dir() const { return dir_; }
  bool real() const { return tmpfs_; }
  // Leaves free_kb of space (tmpfs: a filler file takes the rest) or allows files of free_kb.
  void leave_free(long free_kb) {
    free_kb_ = free_kb;
    if (!tmpfs_) return;
    const std::string filler = dir_ + "/.filler";
    fs::remove(filler);
    struct statvfs st {};
    ASSERT_EQ(::statvfs(dir_.c_str(), &st), 0);
    const long long avail = static_cast<long long>(st.f_bavail) * static_cast<long long>(st.f_frsize);
    const long long fill = avail - free_kb * 1024;
    if (fill <= 0) return;
    const int fd = ::open(filler.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::posix_fallocate(fd, 0, fill), 0);
    ::close(fd);
  }
  // What goes before the command line.
  std::string prefix() const {
    std::string p = "cd " + shell_quote(dir_) + " &&";
    if (!tmpfs_) p += " trap '' XFSZ; prlimit --fsize=" + std::to_string(free_kb_ * 1024) + " --";
    return p;
  }
  // Whether the error says why: the disk is full (SQLite: "database or disk is full"), or
  // under a file-size limit, that limit (SQLite reports it as a full disk too).
  bool says_why(const std::string& err) const {
    return err.find("disk is full") != std::string::npos ||
           (!tmpfs_ && err.find("file-size limit") != std::string::npos);
  }

 private:
  std::string dir_;
  bool tmpfs_ = false;
  long free_kb_ = 0;
};

// Whether a file a command wrote opens in the client that reads it.
::testing::AssertionResult opens(const std::string& path) {
  const std::string q = shell_quote(path);
  const std::string ext = fs::path(path).extension().string();
  std::string cmd;
  if (ext == ".tif") cmd = "gdalinfo -checksum " + q;
  else if (ext == ".gpkg") cmd = "ogrinfo -ro -al -so " + q + " && sqlite3 " + q + " 'PRAGMA integrity_check' | grep -qx ok";
  else if (ext == ".geojson" || ext == ".json" || ext == ".plan")
    cmd = "python3 -c 'import json,sys; json.load(open(sys.argv[1]))' " + q;
  else if (ext == ".kml" || ext == ".gpx" || ext == ".qml" || ext == ".xml")
    cmd = "python3 -c 'import sys,xml.dom.minidom as m; m.parse(sys.argv[1])' " + q;
  else if (ext == ".waypoints") cmd = "head -n1 " + q + " | grep -q 'QGC WPL 110'";
  else if (ext == ".png") cmd = "gdalinfo -checksum " + q;
  else if (ext == ".yml") cmd = "grep -q heatcover " + q;
  else return ::testing::AssertionSuccess();
  const RunResult r = run_shell(cmd + " >/dev/null 2>&1");
  if (r.exit_code != 0) return ::testing::AssertionFailure() << path << " does not open (" << cmd << ")";
  return ::testing::AssertionSuccess();
}

std::vector<std::string> files_under(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); ++it)
    if (it->is_regular_file(ec) && it->path().filename() != ".filler") out.push_back(it->path().string());
  return out;
}

// Runs args on the disk at each free level; returns how many levels refused the command.
// A level either succeeds with every file opening, or exits 7 with one ERROR line that says
// the disk is full and names one of `names`, leaving the folder as it was.
int run_at_fill_levels(SmallDisk& disk, const std::vector<std::string>& args, const std::vector<long>& free_kb,
                       const std::vector<std::string>& names) {
  int refused_levels = 0;
  for (long kb : free_kb) {
    SCOPED_TRACE("free " + std::to_string(kb) + " KB");
    disk.leave_free(kb);
    const auto before = folder_state(disk.dir());
    const BoundedRun run = run_bounded(args, disk.prefix());
    EXPECT_TRUE(finished_cleanly(run));
    if (run.r.exit_code == 0) {
      for (const auto& f : files_under(disk.dir())) EXPECT_TRUE(opens(f));
    } else {
      ++refused_levels;
      EXPECT_TRUE(refused(run, 7, {}));
      EXPECT_TRUE(disk.says_why(run.r.err)) << run.r.err;
      bool named = false;
      for (const auto& n : names) named = named || run.r.err.find(n) != std::string::npos;
      EXPECT_TRUE(named) << "the error names none of the outputs: " << run.r.err;
      auto after = folder_state(disk.dir());
      after.erase(".filler");
      auto expected = before;
      expected.erase(".filler");
      EXPECT_EQ(after, expected) << "files left or changed after a failed write; stderr: " << run.r.err;
    }
    // Clear the outputs for the next level (keeping what the test put there first).
    for (const auto& f : files_under(disk.dir()))
      if (before.count(fs::relative(f, disk.dir()).string()) == 0) fs::remove(f);
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(disk.dir(), ec))
      if (e.is_directory() && before.count(e.path().filename().string() + "/") == 0) fs::remove_all(e.path(), ec);
  }
  return refused_levels;
}

TEST(FullDisk, TileGeoJsonAndGeoPackage) {
  SmallDisk disk("fault-tile");
  for (const std::string out : {"cells.geojson", "cells.gpkg"}) {
    SCOPED_TRACE(out);
    const int refused_levels =
        run_at_fill_levels(disk, {"tile", sample_image(), "-o", out, "-q"}, {0, 40, 6000}, {out});
    EXPECT_EQ(refused_levels, 2);  // 0 and 40 KB cannot hold either file, 6 MB holds both
  }
}

TEST(FullDisk, ClassifyWritesHeatStylesAndReportTogetherOrNothing) {
  const HaitiFixture& f = haiti();
  SmallDisk disk("fault-classify");
  const int refused_levels = run_at_fill_levels(
      disk,
      {"classify", f.image, "--model", f.model, "--srcwin", "0", "0", "20", "20", "-o", "heat.tif", "--report",
       "report.json", "--classes-out", "classes.geojson", "-q"},
      {0, 12, 5000}, {"heat.tif", "report.json", "classes.geojson", "heat.qml", "heat.class.qml"});
  EXPECT_EQ(refused_levels, 2);  // 12 KB holds some of the five files, not all
}

TEST(FullDisk, PlanWithRecordLeavesNeitherRoutesNorAMissionBehind) {
  const HaitiFixture& f = haiti();
  SmallDisk disk("fault-plan");
  // A record with one mission already: a failed plan must leave it as it was.
  ASSERT_TRUE(succeeds({"plan", f.heat, "--launch-file", f.launch, "--endurance", "8km", "--iterations", "50", "-q", "-o",
                        disk.dir() + "/first.geojson", "--record", disk.dir() + "/team.gpkg"}));
  const int refused_levels = run_at_fill_levels(
      disk, {"plan", f.heat, "--launch-file", f.launch, "--endurance", "8km", "--iterations", "50", "-q", "-o", "routes.geojson", "--record",
             "team.gpkg"},
      {8, 3000}, {"routes.geojson", "team.gpkg"});
  EXPECT_EQ(refused_levels, 1);
}

TEST(FullDisk, ExportPerUavFilesAppearTogetherOrNotAtAll) {
  const HaitiFixture& f = haiti();
  SmallDisk disk("fault-export");
  const std::string routes = haiti_run_dir() + "/routes.geojson";
  for (const std::string out : {"mission.plan", "mission.kml", "mission.waypoints", "mission.kmz"}) {
    SCOPED_TRACE(out);
    const std::string stem = fs::path(out).stem().string();
    // 40 KB holds a few of the six per-UAV files, not all of them.
    const int refused_levels = run_at_fill_levels(disk, {"export", routes, "-o", out, "-q"}, {40, 3000}, {stem});
    EXPECT_EQ(refused_levels, 1);
  }
  (void)f;
}

TEST(FullDisk, RunLeavesNoFolderAndNoWorkingFolder) {
  const HaitiFixture& f = haiti();
  SmallDisk disk("fault-run", 16);
  const int refused_levels = run_at_fill_levels(
      disk, {"run", f.image, "--model", f.model, "--srcwin", "0", "0", "25", "25", "--start-cell", "12,12", "--uavs", "2",
             "--endurance", "2km", "--iterations", "30", "-q", "-o", "out"},
      {900}, {"out"});  // the run's folder needs about 1.5 MB: its later stages find the disk full
  EXPECT_EQ(refused_levels, 1);
}

// 3 shells x 8 `plan --record` on one record that none of them has made yet, and a reader
// polling it meanwhile: every plan is recorded, the record is whole, the reader never fails.
TEST(ManyWriters, ThreeShellsOfEightPlansAllRecordedWhileAReaderPolls) {
  const std::string dir = temp_dir("fault-writers");
  const std::string heat = dir + "/heat.tif";
  make_good_heat(heat, 20, 20);
  const std::string bin = shell_quote(HEATCOVER_BIN);
  std::string script = "cd " + shell_quote(dir) + " || exit 9; ";
  script += "w=; ";
  for (int s = 1; s <= 3; ++s)
    script += "( for k in 1 2 3 4 5 6 7 8; do timeout -s KILL 300 " + bin + " plan heat.tif --start-cell 10,10"
              " --uavs 2 --endurance 2km --iterations 30 -q -o r" +
              std::to_string(s) + "-$k.geojson --record team.gpkg 2>>err" + std::to_string(s) +
              ".txt || echo fail >> fails.txt; done ) & w=\"$w $!\"; ";
  script += "( while [ ! -e done ]; do if [ -e team.gpkg ]; then timeout -s KILL 300 " + bin +
            " missions team.gpkg >/dev/null 2>>reader.txt || echo fail >> reader-fails.txt; fi; sleep 0.1; done ) & "
            "r=$!; wait $w; touch done; wait $r; echo ok";
  const RunResult r = run_shell(script);
  ASSERT_NE(r.out.find("ok"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir + "/fails.txt"))
      << read_file(dir + "/err1.txt") << read_file(dir + "/err2.txt") << read_file(dir + "/err3.txt");
  EXPECT_FALSE(file_exists(dir + "/reader-fails.txt")) << read_file(dir + "/reader.txt");
  const RunResult count = run_shell("sqlite3 " + shell_quote(dir + "/team.gpkg") + " 'SELECT COUNT(*) FROM mission'");
  EXPECT_EQ(count.out, "24\n");
  const RunResult check = run_shell("sqlite3 " + shell_quote(dir + "/team.gpkg") + " 'PRAGMA integrity_check'");
  EXPECT_EQ(check.out, "ok\n");
  int routes_files = 0;
  for (const auto& name : list_dir(dir)) routes_files += name[0] == 'r' && name.find(".geojson") != std::string::npos;
  EXPECT_EQ(routes_files, 24);
  for (const auto& name : list_dir(dir)) EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
}

// A lock that another process keeps past the wait: the message names it, the routes file is
// not left behind as if the mission were recorded, and the record is unchanged.
TEST(ManyWriters, ALockHeldPastTheWaitNamesItsHolderAndLeavesNoRoutes) {
  const HaitiFixture& f = haiti();
  const std::string dir = temp_dir("fault-lock");
  ASSERT_TRUE(succeeds({"plan", f.heat, "--launch-file", f.launch, "--endurance", "8km", "--iterations", "20", "-q", "-o",
                        dir + "/first.geojson", "--record", dir + "/team.gpkg"}));
  const auto before = folder_state(dir);
  // sqlite3 holds the write lock for 3 s; plan waits 300 ms.
  const std::string script = "cd " + shell_quote(dir) + " && { (printf 'BEGIN IMMEDIATE;\\n'; sleep 3; "
                             "printf 'ROLLBACK;\\n') | sqlite3 team.gpkg & } ; sleep 0.5; SQLITE_BUSY_TIMEOUT=300 "
                             "timeout -s KILL 300 " + shell_quote(HEATCOVER_BIN) + " plan " + shell_quote(f.heat) +
                             " --launch-file " + shell_quote(f.launch) + " --endurance 8km --iterations 20 -q -o second.geojson "
                             "--record team.gpkg; echo rc=$?; wait";
  const RunResult r = run_shell(script);
  EXPECT_NE(r.out.find("rc=7"), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.err.find("is locked by another process (pid"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sqlite3"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir + "/second.geojson"));
  EXPECT_EQ(folder_state(dir), before);
}

// SIGTERM and SIGINT at several points of `run`: whatever exists under a final name opens,
// and no working folder is left.
class RunSignals : public ::testing::TestWithParam<std::string> {};

TEST_P(RunSignals, WhateverExistsUnderAFinalNameOpens) {
  const HaitiFixture& f = haiti();
  const std::string dir = temp_dir("fault-run-signal-" + GetParam());
  const std::string bin = shell_quote(HEATCOVER_BIN);
  for (const char* delay : {GetParam() == std::string("TERM") ? "0.4" : "1.2"}) {
    SCOPED_TRACE(std::string("after ") + delay + " s");
    const std::string out = dir + "/out";
    fs::remove_all(out);
    const RunResult r = run_shell(
        "cd " + shell_quote(dir) + " && { " + bin + " run " + shell_quote(f.image) +
        " --model " + shell_quote(f.model) + " --srcwin 0 0 40 40 --start-cell 20,20 --uavs 2 --endurance 3km"
        " --iterations 300 -q -o out 2>err.txt & p=$!; sleep " + delay + "; kill -" + GetParam() +
        " $p; wait $p; echo rc=$?; }");
    const bool finished = r.out.find("rc=0") != std::string::npos;
    // 143: the signal came while the program was still being loaded, before main.
    EXPECT_TRUE(finished || r.out.find("rc=130") != std::string::npos || r.out.find("rc=143") != std::string::npos)
        << r.out << read_file(dir + "/err.txt");
    if (fs::exists(out)) {
      for (const auto& file : files_under(out)) EXPECT_TRUE(opens(file));
    }
    if (!finished) {
      EXPECT_FALSE(fs::exists(out)) << "an interrupted run left its folder";
    }
    for (const auto& name : list_dir(dir)) EXPECT_EQ(name.find(".run-"), std::string::npos) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Sig, RunSignals, ::testing::Values("TERM", "INT"));

}  // namespace
