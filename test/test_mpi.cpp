// `stride optimize` over MPI ranks on this machine (mpirun --oversubscribe,
// shared memory only): the same seed gives bitwise the same best.yaml with
// threads or ranks; a resumed MPI run ends like an uninterrupted one; a rank
// that hangs or dies ends the run with a clear error and a checkpoint that
// resumes to the same end; a sweep runs its optimizations on groups of ranks
// with the results of a one-machine run. Built only when Open MPI is found.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

const std::string kExe = STRIDE_EXE;
const std::string kMpiexec = STRIDE_MPIEXEC;
const std::string kTiny = "test/data/tiny_experiment.yaml";
const std::string kSweep = "test/data/tiny_sweep.yaml";

struct CommandResult {
    int status = -1;
    std::string err;
};

class Mpi : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        // CI runs as root without a network: allow root, stay on this machine.
        setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
        setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
        setenv("OMPI_MCA_btl", "self,vader", 0);
        setenv("OMPI_MCA_btl_vader_single_copy_mechanism", "none", 0);
        setenv("OMPI_MCA_oob_tcp_if_include", "lo", 0);
        setenv("OMPI_MCA_rmaps_base_oversubscribe", "1", 0);
        // Sanitized builds: Open MPI (not instrumented) keeps memory until
        // exit; suppress its reports (these variables do nothing otherwise).
        const char* lsan = std::getenv("LSAN_OPTIONS");
        const std::string suppressions = std::string(lsan ? lsan : "") + (lsan && *lsan ? ":" : "") +
                                         "suppressions=" + std::string(STRIDE_SOURCE_DIR) +
                                         "/test/lsan_openmpi.supp";
        setenv("LSAN_OPTIONS", suppressions.c_str(), 1);
        // Frame-pointer unwinding cannot walk Open MPI's frames, so its
        // allocations would not be recognized as its own.
        const char* asan = std::getenv("ASAN_OPTIONS");
        const std::string asanOptions =
            std::string(asan ? asan : "") + (asan && *asan ? ":" : "") + "fast_unwind_on_malloc=0";
        setenv("ASAN_OPTIONS", asanOptions.c_str(), 1);
        std::string tmpl = (fs::temp_directory_path() / "stride_test_mpi_XXXXXX").string();
        ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
        dir_ = new std::string(tmpl);
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir_);
        delete dir_;
    }

    // The reference: a threaded run on one machine, 2 generations of 4.
    static std::string reference() {
        static const std::string best = [] {
            const CommandResult r =
                stride("optimize " + kTiny + " -o " + out("threaded") + " --threads 2 --quiet");
            EXPECT_EQ(r.status, 0) << r.err;
            return readText(out("threaded/best.yaml"));
        }();
        EXPECT_FALSE(best.empty());
        return best;
    }

    // Runs a command line in the source folder, stderr captured; `ranks` > 0
    // runs it under mpirun with that many ranks.
    static CommandResult stride(const std::string& args, int ranks = 0, const std::string& env = "") {
        static int count = 0;
        const std::string err = *dir_ + "/stderr" + std::to_string(++count) + ".txt";
        std::string launcher;
        if (ranks > 0) launcher = "'" + kMpiexec + "' --oversubscribe -np " + std::to_string(ranks) + " ";
        const std::string cmd = "cd '" + std::string(STRIDE_SOURCE_DIR) + "' && " + env + " " + launcher +
                                "'" + kExe + "' " + args + " >/dev/null 2>'" + err + "'";
        const int raw = std::system(cmd.c_str());
        CommandResult r;
        r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
        r.err = readText(err);
        return r;
    }
    static std::string out(const std::string& name) { return *dir_ + "/" + name; }

    static std::string* dir_;
};
std::string* Mpi::dir_ = nullptr;

}  // namespace

TEST_F(Mpi, TwoAndFourRanksGiveTheThreadedRunsBest) {
    for (int ranks : {2, 4}) {
        const std::string dir = out("ranks" + std::to_string(ranks));
        const CommandResult r = stride("optimize " + kTiny + " -o " + dir + " --quiet", ranks);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(readText(dir + "/best.yaml"), reference()) << ranks << " ranks";
        // It did run over the ranks.
        EXPECT_NE(readText(dir + "/summary.yaml").find("ranks: " + std::to_string(ranks)), std::string::npos);
    }
}

TEST_F(Mpi, ResumedRunEndsLikeAnUninterruptedOne) {
    const std::string dir = out("resumed");
    CommandResult r = stride("optimize " + kTiny + " -o " + dir + " --budget 5 --quiet", 2);
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_TRUE(fs::exists(dir + "/checkpoint"));
    EXPECT_NE(readText(dir + "/best.yaml"), reference());  // one generation is not the end
    r = stride("optimize " + kTiny + " -o " + dir + " --resume --quiet", 4);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readText(dir + "/best.yaml"), reference());
}

TEST_F(Mpi, HungRankEndsTheRunWithAClearErrorAndAResumableCheckpoint) {
    const std::string dir = out("hung");
    // Rank 1 stops answering in the second batch; the checkpoint after the first remains.
    // A timeout of 10 s, not 2: under AddressSanitizer on a loaded machine a healthy
    // rank's first candidate took over 2 s, and the run ended before its checkpoint.
    CommandResult r = stride("optimize " + kTiny + " -o " + dir + " --rank-timeout 10 --quiet", 2,
                             "STRIDE_TEST_MPI_FAULT=hang:1:2");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("rank 1 has not returned candidate"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("checkpoint at 5 evaluations, resumes the run with --resume"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir + "/best.yaml"));  // no result from a broken run
    r = stride("optimize " + kTiny + " -o " + dir + " --resume --threads 1 --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readText(dir + "/best.yaml"), reference());
}

TEST_F(Mpi, DeadRankEndsTheRunWithAClearErrorAndAResumableCheckpoint) {
    const std::string dir = out("dead");
    CommandResult r =
        stride("optimize " + kTiny + " -o " + dir + " --quiet", 2, "STRIDE_TEST_MPI_FAULT=exit:1:2");
    EXPECT_NE(r.status, 0);
    // mpirun names the rank that died ("Process name: [[job,1],1]"), and so
    // does stride's rank 0 unless mpirun killed it before it could say so.
    EXPECT_TRUE(r.err.find("rank(s) 1 held candidates of batch 2") != std::string::npos ||
                r.err.find(",1]") != std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir + "/best.yaml"));
    EXPECT_NE(readText(dir + "/checkpoint").find("evaluations: 5\n"), std::string::npos);
    r = stride("optimize " + kTiny + " -o " + dir + " --resume --quiet", 2);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readText(dir + "/best.yaml"), reference());
}

TEST_F(Mpi, SweepRunsItsVariantsOnGroupsOfRanksWithTheOneMachineResults) {
    const CommandResult serial =
        stride("optimize " + kSweep + " -o " + out("sweep_serial") + " --threads 1 --quiet");
    ASSERT_EQ(serial.status, 0) << serial.err;
    // Batches of 2 and 4 ranks: two groups of 2 ranks, one variant each.
    const CommandResult r = stride("optimize " + kSweep + " -o " + out("sweep_mpi"), 4);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("2 optimization(s) of up to 2 candidates per batch on 2 group(s)"),
              std::string::npos)
        << r.err;
    for (const std::string v : {"vmax_x1.4", "weak_vas"}) {
        EXPECT_EQ(readText(out("sweep_mpi/" + v + "/best.yaml")),
                  readText(out("sweep_serial/" + v + "/best.yaml")))
            << v;
        EXPECT_NE(readText(out("sweep_mpi/" + v + "/summary.yaml")).find("ranks: 2"), std::string::npos) << v;
    }
}

// The bound rule's repeat runs with widened bounds: the other ranks must
// decode candidates with them too (they travel with the optimization), or the
// best would differ from the threaded run's.
TEST_F(Mpi, BoundRuleRepeatsGiveTheThreadedRunsBest) {
    const std::string file = "test/data/bound_rule_experiment.yaml";
    CommandResult r = stride("optimize " + file + " -o " + out("rule_threaded") + " --threads 2 --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    r = stride("optimize " + file + " -o " + out("rule_ranks") + " --quiet", 2);
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_TRUE(fs::exists(out("rule_ranks/attempt_1/best.yaml")));  // the rule fired
    EXPECT_EQ(readText(out("rule_ranks/best.yaml")), readText(out("rule_threaded/best.yaml")));
}
