#include "core/AtomicOutput.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "core/Error.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using heatcover::test::file_exists;
using heatcover::test::list_dir;
using heatcover::test::read_file;
using heatcover::test::temp_dir;

TEST(AtomicOutput, NothingAppearsUntilCommit) {
  const std::string dir = temp_dir("atomic");
  const std::string target = dir + "/out.txt";
  {
    AtomicOutput out(target, false);
    std::ofstream(out.temp_path()) << "hello";
    EXPECT_FALSE(file_exists(target));
    out.commit();
  }
  EXPECT_EQ(read_file(target), "hello");
  EXPECT_EQ(list_dir(dir).size(), 1u);
}

TEST(AtomicOutput, AbandonedOutputLeavesNoFileAndKeepsThePreviousOne) {
  const std::string dir = temp_dir("atomic");
  const std::string target = dir + "/out.txt";
  std::ofstream(target) << "previous";
  {
    AtomicOutput out(target, true);
    std::ofstream(out.temp_path()) << "half";
  }
  EXPECT_EQ(read_file(target), "previous");
  EXPECT_EQ(list_dir(dir).size(), 1u);
}

TEST(AtomicOutput, ExistingTargetNeedsOverwrite) {
  const std::string dir = temp_dir("atomic");
  const std::string target = dir + "/out.txt";
  std::ofstream(target) << "mine";
  try {
    AtomicOutput out(target, false);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Output);
    EXPECT_NE(std::string(e.what()).find("--overwrite"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(target), std::string::npos);
  }
  EXPECT_EQ(read_file(target), "mine");
}

// -o /dev/stdout --overwrite as root once replaced the device link by a plain file.
TEST(AtomicOutput, DevicesAndPipesAreNeverReplaced) {
  const std::string dir = temp_dir("atomic-special");
  const std::string fifo = dir + "/pipe.geojson", link = dir + "/null.geojson";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::filesystem::create_symlink("/dev/null", link);
  for (const std::string& target : {fifo, link}) {
    try {
      AtomicOutput out(target, true);
      FAIL() << target;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Output);
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"null.geojson", "pipe.geojson"}));
}

TEST(AtomicOutput, MissingFolderIsRefusedBeforeWriting) {
  EXPECT_THROW(AtomicOutput("/nonexistent-folder-xyz/out.txt", false), Error);
}

TEST(AtomicOutput, TemporaryKeepsTheExtension) {
  const std::string dir = temp_dir("atomic");
  AtomicOutput out(dir + "/cells.gpkg", false);
  EXPECT_EQ(file_extension(out.temp_path()), "gpkg");
}

TEST(AtomicOutputSet, OneExistingTargetStopsAll) {
  const std::string dir = temp_dir("atomic");
  std::ofstream(dir + "/b.plan") << "x";
  EXPECT_THROW(AtomicOutputSet({dir + "/a.plan", dir + "/b.plan"}, false), Error);
  EXPECT_EQ(list_dir(dir).size(), 1u);
}
