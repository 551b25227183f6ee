// Reference data and EMG files in the 101-point stride layout: the shipped
// files load with the documented variables, names match flexibly but as
// documented, and bad files are reported at the right line and column.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "common/atomic_file.h"
#include "common/reference_data.h"

using stride::EmgData;
using stride::InputError;
using stride::ReferenceData;
namespace fs = std::filesystem;
namespace refvar = stride::refvar;

namespace {

// A file of the project's shipped reference folder, data/reference/.
std::string referenceFile(const std::string& name) {
    return std::string(STRIDE_SOURCE_DIR) + "/data/reference/" + name;
}

const std::string kDefaultReference = "running_3.5ms_4subjects_mean_sd.csv";

// A 101-row file: pct_stride then the given columns, each value f(column, i).
std::string strideCsv(const std::vector<std::string>& columns,
                      const std::function<double(std::size_t, std::size_t)>& value,
                      const std::string& comments = "# synthetic\n") {
    std::ostringstream s;
    s << comments << "pct_stride";
    for (const auto& c : columns) s << ',' << c;
    s << '\n';
    for (std::size_t i = 0; i < stride::kStridePoints; ++i) {
        s << i;
        for (std::size_t c = 0; c < columns.size(); ++c) s << ',' << stride::formatNumber(value(c, i));
        s << '\n';
    }
    return s.str();
}

ReferenceData referenceFromText(const std::string& text) {
    return ReferenceData::fromTable(stride::parseCsv(text, "ref.csv"));
}

InputError referenceError(const std::string& text) {
    try {
        referenceFromText(text);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError";
    return InputError("", 0, "", "");
}

InputError emgError(const std::string& text, EmgData::Kind kind) {
    try {
        EmgData::fromTable(stride::parseCsv(text, "emg.csv"), kind);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError";
    return InputError("", 0, "", "");
}

// The shipped file with line `line` (1-based) replaced.
std::string shippedWithLine(std::size_t line, const std::string& replacement) {
    std::istringstream in(stride::readWholeFile(referenceFile(kDefaultReference)));
    std::string out, l;
    for (std::size_t n = 1; std::getline(in, l); ++n) out += (n == line ? replacement : l) + "\n";
    return out;
}

InputError loadError(const std::string& text) {
    const std::string path = (fs::temp_directory_path() / ("stride_ref_" + std::to_string(::getpid()) + ".csv")).string();
    stride::writeFileAtomically(path, text);
    try {
        ReferenceData::load(path);
    } catch (const InputError& e) {
        std::remove(path.c_str());
        return e;
    }
    std::remove(path.c_str());
    ADD_FAILURE() << "no InputError";
    return InputError("", 0, "", "");
}

}  // namespace

// Law: the default reference has 101 points (0..100 %), the five documented
// variables with between-subject SDs, stride-averaged SDs of about 8, 7 and
// 4 deg for hip, knee and ankle, and keeps its provenance comments.
TEST(ReferenceData, ShippedDefaultLoads) {
    const auto ref = ReferenceData::load(referenceFile(kDefaultReference));
    ASSERT_EQ(ref.numPoints(), 101u);
    EXPECT_EQ(ref.pctStride().front(), 0.0);
    EXPECT_EQ(ref.pctStride().back(), 100.0);
    EXPECT_EQ(ref.variables().size(), 5u);
    for (const char* v : {refvar::kHipFlexion, refvar::kKneeAngle, refvar::kAnkleAngle, refvar::kGrfX, refvar::kGrfY}) {
        ASSERT_TRUE(ref.has(v)) << v;
        EXPECT_EQ(ref.mean(v).size(), 101u);
        EXPECT_EQ(ref.sd(v).size(), 101u);
        EXPECT_TRUE(ref.variable(v).sd_between_subjects) << v;
    }
    EXPECT_NEAR(ref.strideSd(refvar::kHipFlexion), 8.0, 0.5);
    EXPECT_NEAR(ref.strideSd(refvar::kKneeAngle), 7.0, 0.5);
    EXPECT_NEAR(ref.strideSd(refvar::kAnkleAngle), 4.0, 0.5);
    // The arithmetic mean over the 101 points, to the file's precision.
    EXPECT_NEAR(ref.strideSd(refvar::kHipFlexion), 8.050147, 1e-5);
    EXPECT_NEAR(ref.strideSd(refvar::kKneeAngle), 7.214722, 1e-5);
    EXPECT_NEAR(ref.strideSd(refvar::kAnkleAngle), 4.042804, 1e-5);
    // Spot values from the file (row 0 and the vGRF peak region).
    EXPECT_DOUBLE_EQ(ref.mean(refvar::kHipFlexion)[0], 28.971);
    EXPECT_DOUBLE_EQ(ref.sd(refvar::kKneeAngle)[0], 9.52773);
    EXPECT_GT(*std::max_element(ref.mean(refvar::kGrfY).begin(), ref.mean(refvar::kGrfY).end()), 2.4);
    ASSERT_FALSE(ref.comments().empty());
    EXPECT_NE(ref.comments().front().find("3.5 m/s"), std::string::npos);
    EXPECT_TRUE(ref.ignoredColumns().empty());
}

// The single-subject files have "_sd" (within-subject) columns: they load too,
// and say that their SD is not between subjects.
TEST(ReferenceData, OtherShippedFilesLoad) {
    for (const char* f : {"fukuchi2017_3subj_run3.5_mean_sd.csv", "dorschky2019_P01_normrunning_stride.csv",
                          "fukuchi2017_RBDS001_run3.5_stride.csv"}) {
        const auto ref = ReferenceData::load(referenceFile(f));
        EXPECT_EQ(ref.numPoints(), 101u) << f;
        EXPECT_TRUE(ref.has(refvar::kKneeAngle)) << f;
    }
    EXPECT_FALSE(ReferenceData::load(referenceFile("dorschky2019_P01_normrunning_stride.csv"))
                     .variable(refvar::kKneeAngle)
                     .sd_between_subjects);
}

// Law: names match after lower-casing and turning punctuation into '_'; the
// between-subject SD wins over a plain SD; "_mean" in a query is accepted.
TEST(ReferenceData, NamesMatchAsDocumented) {
    const auto ref = referenceFromText(strideCsv(
        {"Knee Angle R Deg (mean)", "knee-angle-r-deg-SD", "knee angle r deg sd between", "GRF_y_r_bw_mean",
         "GRF_y_r_bw_std", "n_subjects"},
        [](std::size_t c, std::size_t i) { return c == 2 ? 2.0 : c == 1 ? 9.0 : static_cast<double>(i); }));
    ASSERT_TRUE(ref.has("KNEE_ANGLE_R_DEG"));
    EXPECT_TRUE(ref.has("knee_angle_r_deg_mean"));
    EXPECT_TRUE(ref.has(refvar::kGrfY));
    EXPECT_FALSE(ref.has("knee_angle_r"));  // no guessing of units
    const auto& knee = ref.variable(refvar::kKneeAngle);
    EXPECT_EQ(knee.name, "Knee Angle R Deg");
    EXPECT_EQ(knee.sd_column, "knee angle r deg sd between");
    EXPECT_TRUE(knee.sd_between_subjects);
    EXPECT_DOUBLE_EQ(knee.stride_sd, 2.0);
    EXPECT_EQ(ref.variable(refvar::kGrfY).sd_column, "GRF_y_r_bw_std");
    // The unused plain SD and the unknown column are ignored, and listed.
    EXPECT_EQ(ref.ignoredColumns(), (std::vector<std::string>{"knee-angle-r-deg-SD", "n_subjects"}));
}

// Law: bad content is an InputError at the right line and column.
TEST(ReferenceData, BadContentNamesLineAndColumn) {
    auto noSd = referenceError(strideCsv({"knee_mean"}, [](std::size_t, std::size_t) { return 1.0; }));
    EXPECT_EQ(noSd.line(), 2);
    EXPECT_EQ(noSd.key(), "knee_mean");

    auto noMean = referenceError(
        strideCsv({"knee_mean", "knee_sd", "hip_sd"}, [](std::size_t, std::size_t) { return 1.0; }));
    EXPECT_EQ(noMean.key(), "hip_sd");

    auto negative = referenceError(strideCsv({"knee_mean", "knee_sd"}, [](std::size_t c, std::size_t i) {
        return c == 1 && i == 40 ? -1.0 : 1.0;
    }));
    EXPECT_EQ(negative.line(), 2 + 40 + 1);  // comment, header, then row 40
    EXPECT_EQ(negative.key(), "knee_sd");

    auto zeroSd = referenceError(strideCsv({"knee_mean", "knee_sd"}, [](std::size_t c, std::size_t) { return c ? 0.0 : 1.0; }));
    EXPECT_EQ(zeroSd.key(), "knee_sd");

    auto clash = referenceError(strideCsv({"Knee_mean", "knee mean", "knee_sd"}, [](std::size_t, std::size_t) { return 1.0; }));
    EXPECT_EQ(clash.key(), "knee mean");

    auto notPct = referenceError("time,knee_mean,knee_sd\n0,1,1\n");
    EXPECT_EQ(notPct.key(), "time");
    EXPECT_EQ(notPct.line(), 1);

    auto fewRows = referenceError("pct_stride,knee_mean,knee_sd\n0,1,1\n50,1,1\n100,1,1\n");
    EXPECT_NE(fewRows.reason().find("101"), std::string::npos) << fewRows.what();

    const auto ref = referenceFromText(strideCsv({"knee_mean", "knee_sd"}, [](std::size_t, std::size_t) { return 1.0; }));
    try {
        ref.variable(refvar::kHipFlexion);
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 2);  // the header line
        EXPECT_EQ(e.key(), refvar::kHipFlexion);
        EXPECT_NE(e.reason().find("knee"), std::string::npos) << e.what();
    }
}

// Law: a damaged copy of the shipped file is reported at the damaged line.
// (The file has 5 comment lines, the header on line 6, pct 0 on line 7.)
TEST(ReferenceData, DamagedShippedFileNamesTheLine) {
    auto ragged = loadError(shippedWithLine(19, "12,28.5,4.8,-43.8"));
    EXPECT_EQ(ragged.line(), 19);
    EXPECT_NE(ragged.reason().find("ragged"), std::string::npos) << ragged.what();

    auto text = loadError(shippedWithLine(20, "13,27.6,4.68,-44.47,6.60,18.79,3.17,-0.165,n/a,2.57,0.132"));
    EXPECT_EQ(text.line(), 20);
    EXPECT_EQ(text.key(), "GRF_x_r_bw_sd_between");

    auto pct = loadError(shippedWithLine(21, "14.5,26.4,4.56,-44.68,6.27,20.21,2.93,-0.111,0.042,2.57,0.144"));
    EXPECT_EQ(pct.line(), 21);
    EXPECT_EQ(pct.key(), "pct_stride");

    // Ankle columns renamed: looking the ankle up is a missing column, at the header.
    const std::string header =
        "pct_stride,hip_flexion_r_deg_mean,hip_flexion_r_deg_sd_between,knee_angle_r_deg_mean,"
        "knee_angle_r_deg_sd_between,ankle_r_deg_mean,ankle_r_deg_sd_between,"
        "GRF_x_r_bw_mean,GRF_x_r_bw_sd_between,GRF_y_r_bw_mean,GRF_y_r_bw_sd_between";
    const auto ref = referenceFromText(shippedWithLine(6, header));
    EXPECT_TRUE(ref.has("ankle_r_deg"));
    try {
        ref.variable(refvar::kAnkleAngle);
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 6);
        EXPECT_EQ(e.key(), refvar::kAnkleAngle);
    }
}

TEST(ReferenceData, MissingFileIsAnInputError) {
    try {
        ReferenceData::load("/nonexistent/ref.csv");
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "/nonexistent/ref.csv");
        EXPECT_EQ(e.line(), 0);
    }
}

// Law: an EMG file is a column per muscle (a "_mean" column counts as the
// muscle, SD columns are skipped); names match like the reference's.
TEST(EmgData, EnvelopesLoadByMuscle) {
    const auto emg = EmgData::fromTable(
        stride::parseCsv(strideCsv({"VAS", "GAS_mean", "GAS_sd"},
                                   [](std::size_t c, std::size_t i) { return c == 0 ? i / 100.0 : 0.5; }),
                         "emg.csv"),
        EmgData::Kind::Envelope);
    EXPECT_EQ(emg.muscles(), (std::vector<std::string>{"VAS", "GAS"}));
    EXPECT_TRUE(emg.has("vas"));
    EXPECT_DOUBLE_EQ(emg.curve("vas")[100], 1.0);
    EXPECT_DOUBLE_EQ(emg.curve("GAS")[3], 0.5);
    EXPECT_FALSE(emg.has("SOL"));
    EXPECT_THROW(emg.curve("SOL"), InputError);
}

TEST(EmgData, BadValuesNameLineAndMuscle) {
    auto negative = emgError(strideCsv({"VAS"}, [](std::size_t, std::size_t i) { return i == 10 ? -0.1 : 0.2; }),
                             EmgData::Kind::Envelope);
    EXPECT_EQ(negative.line(), 13);
    EXPECT_EQ(negative.key(), "VAS");
    auto notBinary = emgError(strideCsv({"VAS", "TA"}, [](std::size_t c, std::size_t i) { return c == 1 && i == 0 ? 0.5 : 1.0; }),
                              EmgData::Kind::OnOff);
    EXPECT_EQ(notBinary.line(), 3);
    EXPECT_EQ(notBinary.key(), "TA");
    const auto timing = EmgData::fromTable(
        stride::parseCsv(strideCsv({"TA"}, [](std::size_t, std::size_t i) { return i < 30 ? 1.0 : 0.0; }), "t.csv"),
        EmgData::Kind::OnOff);
    EXPECT_EQ(timing.kind(), EmgData::Kind::OnOff);
    EXPECT_EQ(timing.curve("ta")[29], 1.0);
}
