// common/run_directory.h: a directory is one whole run or marked INCOMPLETE;
// a previous run is refused unless replaced (--force) or resumed; bad input
// leaves no directory behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/run_directory.h"

namespace fs = std::filesystem;

namespace {

class RunDir : public ::testing::Test {
protected:
    void SetUp() override {
        std::string tmpl = (fs::temp_directory_path() / "stride_rundir_XXXXXX").string();
        ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
        root_ = tmpl;
    }
    void TearDown() override { fs::remove_all(root_); }
    static void touch(const fs::path& p) { std::ofstream(p) << "x"; }
    std::string root_;
};

}  // namespace

TEST_F(RunDir, AnExistingRunIsRefusedUnlessForcedOrResumed) {
    const std::string d = root_ + "/run";
    EXPECT_NO_THROW(stride::checkRunDirectory(d, false, false));  // none yet
    fs::create_directory(d);
    touch(d + "/.hidden");
    EXPECT_NO_THROW(stride::checkRunDirectory(d, false, false));  // empty but for hidden files
    touch(d + "/summary.yaml");
    EXPECT_THROW(stride::checkRunDirectory(d, false, false), stride::InputError);
    EXPECT_NO_THROW(stride::checkRunDirectory(d, true, false));
    EXPECT_NO_THROW(stride::checkRunDirectory(d, false, true));
    touch(root_ + "/file");
    EXPECT_THROW(stride::checkRunDirectory(root_ + "/file", true, false), stride::InputError);
}

TEST_F(RunDir, AFreshRunReplacesOnlyItsOwnFilesAndIsMarkedUntilFinished) {
    const std::string d = root_ + "/run";
    fs::create_directories(d + "/attempt_0");
    for (const char* f : {"summary.yaml", "states.sto", "notes.txt", ".checkpoint.tmp.Ab12Cd"}) touch(d + "/" + f);
    stride::RunDirectory run(d, {"summary.yaml", "states.sto", "attempt_*"}, false);
    run.begin();
    EXPECT_TRUE(stride::isIncompleteRun(d));
    EXPECT_FALSE(fs::exists(d + "/summary.yaml"));
    EXPECT_FALSE(fs::exists(d + "/states.sto"));
    EXPECT_FALSE(fs::exists(d + "/attempt_0"));
    EXPECT_FALSE(fs::exists(d + "/.checkpoint.tmp.Ab12Cd")) << "a stale temporary stays";
    EXPECT_TRUE(fs::exists(d + "/notes.txt")) << "a file the run does not write was removed";
    stride::writeFileAtomically(d + "/summary.yaml", "status: ok\n");
    run.finish();
    EXPECT_FALSE(stride::isIncompleteRun(d));
}

TEST_F(RunDir, AResumeKeepsTheFilesAndAFailureKeepsTheMarker) {
    const std::string d = root_ + "/run";
    fs::create_directory(d);
    touch(d + "/checkpoint");
    try {
        stride::RunDirectory run(d, {"checkpoint"}, true);
        run.begin();
        EXPECT_TRUE(fs::exists(d + "/checkpoint"));
        throw std::runtime_error("the simulation failed");
    } catch (const std::runtime_error&) {
    }
    EXPECT_TRUE(stride::isIncompleteRun(d)) << "a failed run must stay marked";
}

TEST_F(RunDir, AnErrorBeforeAnyFileLeavesNoDirectory) {
    const std::string d = root_ + "/a/b";
    try {
        stride::RunDirectory run(d, {}, false);
        run.begin();
        throw stride::InputError("x.yaml", 3, "key", "found late");
    } catch (const stride::InputError&) {
    }
    EXPECT_FALSE(fs::exists(d));
}

TEST_F(RunDir, AnUnwritableDirectoryIsAFailedWriteNamingThePath) {
    touch(root_ + "/file");
    try {
        stride::RunDirectory run(root_ + "/file/sub", {}, false);
        run.begin();
        FAIL();
    } catch (const stride::FileWriteError& e) {
        EXPECT_NE(std::string(e.what()).find(root_ + "/file"), std::string::npos) << e.what();
    }
}
