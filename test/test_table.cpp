// Tables on disk: CSV and OpenSim .sto round-trip exactly and byte-for-byte,
// bad files are reported with file, line and column, and files are replaced
// atomically.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/atomic_file.h"
#include "common/table.h"

using stride::InputError;
using stride::Table;
namespace fs = std::filesystem;

namespace {

// A fresh directory per test, removed afterwards.
class TempDir {
public:
    TempDir() {
        std::string pattern = (fs::temp_directory_path() / "stride_test_XXXXXX").string();
        char* made = ::mkdtemp(pattern.data());
        if (!made) throw std::runtime_error("mkdtemp failed");
        path_ = made;
    }
    ~TempDir() {
        std::error_code ec;
        fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(path_, ec);
    }
    std::string file(const std::string& name) const { return (fs::path(path_) / name).string(); }
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

std::string slurp(const std::string& path) { return stride::readWholeFile(path); }

void spit(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

// Values that a fixed %.10g would not carry exactly.
Table sampleTable() {
    Table t;
    t.name = "stride_outputs";
    t.in_degrees = true;
    t.comments = {"source: a test", "", "speed 3.5 m/s; signs: flexion +"};
    t.columns = {"time", "hip_flexion_r", "GRF_y_r_bw"};
    t.rows = {{0.0, 1.0 / 3.0, -1e-300},
              {0.001, 123456789.123456789, 2.5},
              {0.1, -0.0, 6.02214076e23},
              {0.7335, std::nextafter(1.0, 2.0), 0.1 + 0.2}};
    return t;
}

void expectSameValues(const Table& a, const Table& b) {
    ASSERT_EQ(a.columns, b.columns);
    ASSERT_EQ(a.rows.size(), b.rows.size());
    for (std::size_t r = 0; r < a.rows.size(); ++r)
        for (std::size_t c = 0; c < a.columns.size(); ++c)
            EXPECT_EQ(a.rows[r][c], b.rows[r][c]) << "row " << r << " column " << a.columns[c];
}

InputError csvError(const std::string& text) {
    try {
        stride::parseCsv(text, "bad.csv");
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return InputError("", 0, "", "");
}

InputError stoError(const std::string& text) {
    try {
        stride::parseSto(text, "bad.sto");
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return InputError("", 0, "", "");
}

}  // namespace

// Law: the shortest round-trip text reads back to the identical double.
TEST(Numbers, FormatReadsBackExactly) {
    for (double x : {0.0, 1.0 / 3.0, 0.1, 1e-320, -2.5e300, 123456789.123456789, 7.0, -0.0}) {
        double y = 0;
        ASSERT_TRUE(stride::parseNumber(stride::formatNumber(x), y)) << x;
        EXPECT_EQ(x, y);
        EXPECT_EQ(std::signbit(x), std::signbit(y));
    }
    EXPECT_EQ(stride::formatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(stride::formatNumber(-std::numeric_limits<double>::infinity()), "-inf");
    EXPECT_EQ(stride::formatNumber(0.25), "0.25");
}

// Law: a cell is a number only if all of it is one.
TEST(Numbers, ParseAcceptsNumbersOnly) {
    double v = 0;
    EXPECT_TRUE(stride::parseNumber(" +1.5 ", v));
    EXPECT_EQ(v, 1.5);
    EXPECT_TRUE(stride::parseNumber("-2e3", v));
    EXPECT_EQ(v, -2000.0);
    EXPECT_TRUE(stride::parseNumber("nan", v));
    EXPECT_TRUE(std::isnan(v));
    for (const char* bad : {"", " ", "abc", "1.2.3", "1,5", "1 2", "++1", "0x10", "1e999", "--1"})
        EXPECT_FALSE(stride::parseNumber(bad, v)) << "'" << bad << "'";
}

// Law: write then read gives the same names, comments and values; writing the
// same table twice gives identical bytes.
TEST(Csv, RoundTripIsExactAndBytesAreStable) {
    TempDir dir;
    const Table t = sampleTable();
    stride::writeCsv(t, dir.file("a.csv"));
    const Table back = stride::readCsv(dir.file("a.csv"));
    expectSameValues(t, back);
    EXPECT_EQ(back.comments, t.comments);
    EXPECT_EQ(back.header_line, 4);
    EXPECT_EQ(back.lineOfRow(0), 5);
    stride::writeCsv(back, dir.file("b.csv"));
    stride::writeCsv(t, dir.file("c.csv"));
    EXPECT_EQ(slurp(dir.file("a.csv")), slurp(dir.file("b.csv")));
    EXPECT_EQ(slurp(dir.file("a.csv")), slurp(dir.file("c.csv")));
    EXPECT_EQ(slurp(dir.file("a.csv")).rfind("# source: a test\n#\n# speed", 0), 0u);
}

TEST(Csv, ReadsCommentsCrLfBlankLinesAndQuotedNames) {
    const Table t = stride::parseCsv("#a\r\n# b\r\n\r\n\"x\", y \r\n1, 2\r\n\r\n#late\r\n3,4\r\n", "in.csv");
    EXPECT_EQ(t.comments, (std::vector<std::string>{"a", "b", "late"}));
    EXPECT_EQ(t.columns, (std::vector<std::string>{"x", "y"}));
    EXPECT_EQ(t.column("y"), (std::vector<double>{2, 4}));
    EXPECT_EQ(t.lineOfRow(1), 8);
    EXPECT_EQ(stride::parseCsv("\xEF\xBB\xBFpct,x\n0,1\n", "bom.csv").columns.front(), "pct");
    // Spaces inside the quotes are trimmed too, so that writing the table and
    // reading it back gives the same names (found by fuzz/fuzz_csv).
    const Table q = stride::parseCsv("\" pct \",\"\tVAS_mean \"\n0,1\n", "quoted.csv");
    EXPECT_EQ(q.columns, (std::vector<std::string>{"pct", "VAS_mean"}));
    EXPECT_EQ(stride::parseCsv(stride::formatCsv(q), "again.csv").columns, q.columns);
    EXPECT_THROW(stride::parseCsv("\"  \",x\n1,2\n", "blank.csv"), InputError);  // empty once trimmed
    EXPECT_EQ(stride::parseCsv("\"\xEF\xBB\xBFpct\",x\n0,1\n", "bom_in_quotes.csv").columns.front(), "pct");
    // A name with two marks loses both, so that it reads back the same after a
    // write (found by fuzz/fuzz_csv: a comment line first, then the marks).
    const Table twoMarks = stride::parseCsv("# c\n\xEF\xBB\xBF\xEF\xBB\xBFseg\n", "two_marks.csv");
    EXPECT_EQ(twoMarks.columns.front(), "seg");
    EXPECT_EQ(stride::parseCsv(stride::formatCsv(twoMarks), "again.csv").columns, twoMarks.columns);
    // A quoted first name may start with '#'; written, it is quoted again (a
    // bare '#' line is a comment), and a '#' after a stray '\r' is a comment.
    const Table hash = stride::parseCsv("\"#n\",x\n0,1\n", "hash.csv");
    EXPECT_EQ(hash.columns.front(), "#n");
    EXPECT_EQ(stride::parseCsv(stride::formatCsv(hash), "again.csv").columns, hash.columns);
    EXPECT_EQ(stride::parseCsv("\r# note\nx\n1\n", "cr.csv").comments, (std::vector<std::string>{"note"}));
}

// Law: every bad file names the file and the 1-based line (and the column
// where there is one).
TEST(Csv, BadFilesNameFileLineAndColumn) {
    auto ragged = csvError("# c\na,b,c\n1,2,3\n4,5\n");
    EXPECT_EQ(ragged.file(), "bad.csv");
    EXPECT_EQ(ragged.line(), 4);
    EXPECT_NE(ragged.reason().find("ragged"), std::string::npos) << ragged.what();

    auto nonNumeric = csvError("a,b\n1,2\n3,x4\n");
    EXPECT_EQ(nonNumeric.line(), 3);
    EXPECT_EQ(nonNumeric.key(), "b");
    EXPECT_NE(std::string(nonNumeric.what()).find("bad.csv:3: key 'b'"), std::string::npos) << nonNumeric.what();

    auto empty = csvError("1,\n");
    EXPECT_EQ(empty.line(), 1);  // a header with an empty name

    auto duplicate = csvError("a,b,a\n");
    EXPECT_EQ(duplicate.key(), "a");

    EXPECT_EQ(csvError("# only comments\n\n").line(), 0);

    const Table t = stride::parseCsv("# c\n\na,b\n1,2\n", "ok.csv");
    try {
        t.column("knee");
        ADD_FAILURE() << "no InputError for a missing column";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "ok.csv");
        EXPECT_EQ(e.line(), 3);  // the header line
        EXPECT_EQ(e.key(), "knee");
    }
}

TEST(Csv, MissingFileIsAnInputError) {
    TempDir dir;
    try {
        stride::readCsv(dir.file("nope.csv"));
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), dir.file("nope.csv"));
        EXPECT_EQ(e.line(), 0);
    }
}

// Law: the .sto header is the OpenSim Storage header (name, version=1, nRows,
// nColumns with time, inDegrees, endheader), tab-separated, "time" first.
TEST(Sto, HeaderIsOpenSimStorage) {
    Table t;
    t.name = "states";
    t.columns = {"time", "knee"};
    t.rows = {{0, 1.5}, {0.01, -2}};
    t.comments = {"made by stride"};
    EXPECT_EQ(stride::formatSto(t),
              "states\n"
              "version=1\n"
              "nRows=2\n"
              "nColumns=2\n"
              "inDegrees=no\n"
              "DataType=double\n"
              "# made by stride\n"
              "endheader\n"
              "time\tknee\n"
              "0\t1.5\n"
              "0.01\t-2\n");
}

TEST(Sto, RoundTripIsExactAndBytesAreStable) {
    TempDir dir;
    const Table t = sampleTable();
    stride::writeSto(t, dir.file("a.sto"));
    const Table back = stride::readSto(dir.file("a.sto"));
    expectSameValues(t, back);
    EXPECT_EQ(back.comments, t.comments);
    EXPECT_EQ(back.name, t.name);
    EXPECT_TRUE(back.in_degrees);
    stride::writeSto(back, dir.file("b.sto"));
    stride::writeTable(t, dir.file("c.sto"));  // by extension
    EXPECT_EQ(slurp(dir.file("a.sto")), slurp(dir.file("b.sto")));
    EXPECT_EQ(slurp(dir.file("a.sto")), slurp(dir.file("c.sto")));
    expectSameValues(t, stride::readTable(dir.file("c.sto")));
}

// Files as OpenSim writes them: the legacy Storage class (version=1, with a
// description) and OpenSim 4's STOFileAdapter (version=3, DataType, no nRows).
TEST(Sto, ReadsFilesWrittenByOpenSim) {
    const Table legacy = stride::parseSto(
        "Coordinates\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\n\n"
        "Units are S.I. units (second, meters, Newtons, ...)\n"
        "Angles are in degrees.\n\nendheader\n"
        "time\tpelvis_tilt\tknee_angle_r\t\n"
        "      0.00000000\t     -3.01\t     -5.5\n"
        "      0.01000000\t     -3.02\t     -6.5\n",
        "legacy.sto");
    EXPECT_EQ(legacy.name, "Coordinates");
    EXPECT_TRUE(legacy.in_degrees);
    EXPECT_EQ(legacy.columns, (std::vector<std::string>{"time", "pelvis_tilt", "knee_angle_r"}));
    EXPECT_EQ(legacy.column("knee_angle_r"), (std::vector<double>{-5.5, -6.5}));
    EXPECT_EQ(legacy.comments.size(), 2u);  // the two description lines

    const Table adapter = stride::parseSto(
        "inDegrees=no\nDataType=double\nversion=3\nOpenSimVersion=4.4\nendheader\n"
        "time\ta\tb\n0\t1\t2\n0.5\t3\t4\n",
        "adapter.sto");
    EXPECT_EQ(adapter.numRows(), 2u);
    EXPECT_EQ(adapter.column("b"), (std::vector<double>{2, 4}));

    const Table spaces = stride::parseSto("old\nnRows=1\nnColumns=2\nendheader\ntime  x\n0.5   7\n", "old.mot");
    EXPECT_EQ(spaces.column("x"), (std::vector<double>{7}));
}

TEST(Sto, BadFilesNameFileLineAndColumn) {
    const std::string head = "s\nversion=1\nnRows=2\nnColumns=2\ninDegrees=no\nendheader\ntime\tx\n";
    EXPECT_EQ(stoError(head + "0\t1\n1\n").line(), 9);  // ragged
    auto cell = stoError(head + "0\t1\n1\tabc\n");
    EXPECT_EQ(cell.line(), 9);
    EXPECT_EQ(cell.key(), "x");
    auto truncated = stoError(head + "0\t1\n");
    EXPECT_EQ(truncated.line(), 3);  // the nRows line
    EXPECT_EQ(truncated.key(), "nRows");
    EXPECT_EQ(stoError("s\nversion=1\nnRows=0\n").line(), 0);  // no endheader
    auto notTime = stoError("s\nendheader\nt\tx\n0\t1\n");
    EXPECT_EQ(notTime.line(), 3);
    auto degrees = stoError("s\ninDegrees=maybe\nendheader\ntime\n");
    EXPECT_EQ(degrees.line(), 2);
    EXPECT_EQ(degrees.key(), "inDegrees");
    EXPECT_EQ(stoError("s\nDataType=Vec3\nendheader\ntime\n").key(), "DataType");
}

TEST(Sto, RefusesTablesOpenSimCannotRead) {
    Table t;
    t.columns = {"x", "time"};
    EXPECT_THROW(stride::formatSto(t), std::invalid_argument);
    t.columns = {"time", "knee angle"};
    EXPECT_THROW(stride::formatSto(t), std::invalid_argument);
    t.columns = {"time", "knee"};
    t.rows = {{0.0}};
    EXPECT_THROW(stride::formatSto(t), std::invalid_argument);  // ragged
    t.rows = {{0.0, 1.0}};
    t.name = "3 rows";
    EXPECT_THROW(stride::formatSto(t), std::invalid_argument);  // would read as data
}

// Law: after a write, the target holds exactly the new bytes and no temporary
// is left; an unwritable place gives an error naming the path.
TEST(AtomicFile, ReplacesWholeFileAndLeavesNoTemporary) {
    TempDir dir;
    const std::string target = dir.file("checkpoint.yaml");
    stride::writeFileAtomically(target, "first\n");
    stride::writeFileAtomically(target, "second, longer\n");
    EXPECT_EQ(slurp(target), "second, longer\n");
    std::size_t entries = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) {
        ++entries;
        EXPECT_EQ(e.path().filename(), "checkpoint.yaml");
    }
    EXPECT_EQ(entries, 1u);
    struct stat info {};
    ASSERT_EQ(::stat(target.c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, 0644u);
    stride::writeFileAtomically(target, "");
    EXPECT_EQ(slurp(target), "");
}

TEST(AtomicFile, MissingDirectoryIsAClearError) {
    TempDir dir;
    const std::string target = dir.file("no/such/dir/out.csv");
    try {
        stride::writeFileAtomically(target, "x");
        ADD_FAILURE() << "no error";
    } catch (const stride::FileWriteError& e) {
        EXPECT_EQ(e.path(), target);
        EXPECT_NE(std::string(e.what()).find(target), std::string::npos) << e.what();
    }
    EXPECT_THROW(stride::writeCsv(sampleTable(), target), std::runtime_error);
}

TEST(AtomicFile, UnwritableDirectoryIsAClearError) {
    TempDir dir;
    fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
    // root may write into a read-only directory; /proc takes no new files from anyone.
    const bool canWriteAnyway = ::access(dir.path().c_str(), W_OK) == 0;
    const std::string target = canWriteAnyway ? std::string("/proc/stride_test_out.csv") : dir.file("out.csv");
    try {
        stride::writeFileAtomically(target, "x");
        ADD_FAILURE() << "no error writing " << target;
    } catch (const stride::FileWriteError& e) {
        EXPECT_EQ(e.path(), target);
        EXPECT_NE(std::string(e.what()).find("cannot create a file in directory"), std::string::npos) << e.what();
    }
}
