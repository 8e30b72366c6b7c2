#include "core/OutputBatch.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/AtomicOutput.hpp"
#include "core/CheckedFile.hpp"
#include "core/Error.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using heatcover::test::file_exists;
using heatcover::test::list_dir;
using heatcover::test::read_file;
using heatcover::test::temp_dir;

TEST(OutputBatch, OutputsAppearTogetherOnlyWhenTheBatchCommits) {
  const std::string dir = temp_dir("batch");
  OutputBatch batch;
  for (const char* name : {"a.txt", "b.txt"}) {
    AtomicOutput out(dir + "/" + name, false);
    write_file_checked(out.temp_path(), name, out.target());
    out.commit();
  }
  EXPECT_FALSE(file_exists(dir + "/a.txt"));
  // A step that completes an output after it was written finds it under its temporary name.
  EXPECT_NE(pending_path(dir + "/a.txt"), dir + "/a.txt");
  EXPECT_EQ(read_file(pending_path(dir + "/b.txt")), "b.txt");
  batch.commit();
  EXPECT_EQ(read_file(dir + "/a.txt"), "a.txt");
  EXPECT_EQ(read_file(dir + "/b.txt"), "b.txt");
  EXPECT_EQ(list_dir(dir).size(), 2u);
  EXPECT_EQ(pending_path(dir + "/a.txt"), dir + "/a.txt");
}

TEST(OutputBatch, ABatchEndedWithoutCommitLeavesNothingNewAndTheOldFilesAsTheyWere) {
  const std::string dir = temp_dir("batch");
  std::ofstream(dir + "/old.txt") << "previous";
  {
    OutputBatch batch;
    AtomicOutput replaced(dir + "/old.txt", true);
    write_file_checked(replaced.temp_path(), "new", replaced.target());
    replaced.commit();
    AtomicOutput fresh(dir + "/new.txt", false);
    write_file_checked(fresh.temp_path(), "new", fresh.target());
    fresh.commit();
    // The command fails here: the batch goes out of scope uncommitted.
  }
  EXPECT_EQ(read_file(dir + "/old.txt"), "previous");
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"old.txt"});
}

TEST(OutputBatch, InnerBatchesJoinTheOuterAndImmediateOutputsMoveAtOnce) {
  const std::string dir = temp_dir("batch");
  OutputBatch outer;
  {
    OutputBatch inner;
    AtomicOutput out(dir + "/inner.txt", false);
    write_file_checked(out.temp_path(), "x", out.target());
    out.commit();
    inner.commit();  // the outer batch commits
  }
  EXPECT_FALSE(file_exists(dir + "/inner.txt"));
  {
    const ImmediateOutputs immediate;
    AtomicOutput out(dir + "/now.txt", false);
    write_file_checked(out.temp_path(), "y", out.target());
    out.commit();
    EXPECT_TRUE(file_exists(dir + "/now.txt"));
  }
  outer.commit();
  EXPECT_TRUE(file_exists(dir + "/inner.txt"));
}

TEST(CheckedFile, AFullDeviceIsAnOutputErrorSayingTheDiskIsFull) {
  // /dev/full fails every write with ENOSPC, as a full disk does.
  try {
    write_file_checked("/dev/full", std::string(100000, 'x'), "routes.geojson");
    FAIL() << "a write to /dev/full was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::Output);
    EXPECT_EQ(e.path(), "routes.geojson");
    EXPECT_NE(e.message().find("the disk is full"), std::string::npos) << e.what();
  }
  EXPECT_NE(write_error_text(EFBIG).find("file-size limit"), std::string::npos);
  EXPECT_NE(write_error_text(EIO).find("input/output"), std::string::npos);
}
