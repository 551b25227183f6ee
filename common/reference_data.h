// Human reference data over one stride, in the 101-point layout of
// data/reference/ (data/README.md): one row per percent of the
// stride, 0 % = right heel strike, 100 % = the next one.
//
// Reference file (ReferenceData):
//   # comment lines (source, processing, signs), kept for provenance
//   pct_stride,<var>_mean,<var>_sd_between,<var>_mean,<var>_sd,...
//   0,28.971,11.1055,...
//   ... 101 rows, pct_stride = 0, 1, ..., 100
//
// Column names are matched after normalization: lower case, every run of
// characters other than a-z and 0-9 becomes '_', leading and trailing '_'
// dropped ("GRF_y_r_bw_mean", "grf y (r, BW) mean" and "GRF-y-r-bw-mean" are
// the same name). Two columns that normalize to the same name are an error.
// - The first column is the stride percentage: pct_stride (or percent_stride,
//   stride_pct, pct); its values must be 0, 1, ..., 100 (within 1e-6).
// - A variable <var> is a "<var>_mean" column with an SD column, looked for in
//   this order: "<var>_sd_between" (between-subject SD, what the tracking
//   objective wants), "<var>_sd", "<var>_sd_within", "<var>_std". The first
//   one found is used (ReferenceCurve::sd_column says which) and any other is
//   ignored; a mean without any SD column, or an SD column without its mean,
//   is an error.
// - Any other column is ignored (ReferenceData::ignoredColumns lists them).
// - Means must be finite, SDs finite and >= 0, and the stride-averaged SD > 0
//   (it divides the tracking error).
// The stride-averaged SD is the arithmetic mean of the SD over all 101 points
// (0 % and 100 % both count, as in the tracking sum over the 101 points).
// Variables are looked up by the normalized <var> (a trailing "_mean" in the
// query is accepted); the documented names are in namespace refvar.
//
// EMG file (EmgData), same layout, one column per muscle:
//   # comment lines
//   pct_stride,GMAX,IL,HAM,RF,VAS,BF,GAS,SOL,TA
//   0,0.12,...
// Column names are muscle names as in the model file (matched normalized, so
// "vas" finds "VAS"). A "<muscle>_mean" column counts as <muscle>, and
// "<muscle>_sd..." / "_std" columns are ignored, so a mean/SD envelope file
// also loads. Envelopes: values finite and >= 0, any scale (ZLCC does not depend
// on it). On/off timing: values exactly 0 (off) or 1 (on). Muscles not in the
// file are simply not compared.
//
// Every content error is an InputError naming the file, the 1-based line and
// the column.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "common/table.h"

namespace stride {

// Points of the stride layout (0..100 %).
inline constexpr std::size_t kStridePoints = 101;

// The documented variable names of the reference files (OpenSim signs: hip
// flexion +, knee flexion -, ankle dorsiflexion +; GRF in body weights,
// x + = direction of running, y + = up).
namespace refvar {
inline constexpr const char* kHipFlexion = "hip_flexion_r_deg";
inline constexpr const char* kKneeAngle = "knee_angle_r_deg";
inline constexpr const char* kAnkleAngle = "ankle_angle_r_deg";
inline constexpr const char* kGrfX = "GRF_x_r_bw";
inline constexpr const char* kGrfY = "GRF_y_r_bw";
}  // namespace refvar

// Lower case; runs of characters other than [a-z0-9] -> '_'; no leading or
// trailing '_'.
std::string normalizeColumnName(const std::string& name);

struct ReferenceCurve {
    std::string name;          // <var> as written in the file (the _mean column without "_mean")
    std::vector<double> mean;  // kStridePoints values
    std::vector<double> sd;    // kStridePoints values
    double stride_sd = 0.0;    // mean of sd over the stride
    std::string sd_column;     // the column the SD came from, as written
    bool sd_between_subjects = false;  // the SD came from a "_sd_between" column
};

class ReferenceData {
public:
    static ReferenceData load(const std::string& path);
    // From a table read by parseCsv/readCsv (its file and lines go into errors).
    static ReferenceData fromTable(const Table& table);

    const std::string& file() const { return file_; }
    const std::vector<std::string>& comments() const { return comments_; }
    const std::vector<double>& pctStride() const { return pct_; }
    std::size_t numPoints() const { return pct_.size(); }

    // Variable names as written, in file order.
    std::vector<std::string> variables() const;
    const std::vector<std::string>& ignoredColumns() const { return ignored_; }
    bool has(const std::string& variable) const;
    // InputError(file, header line, variable, "no such variable ...") if absent.
    const ReferenceCurve& variable(const std::string& variable) const;
    const std::vector<double>& mean(const std::string& v) const { return variable(v).mean; }
    const std::vector<double>& sd(const std::string& v) const { return variable(v).sd; }
    double strideSd(const std::string& v) const { return variable(v).stride_sd; }

private:
    std::string file_;
    int header_line_ = 0;
    std::vector<std::string> comments_;
    std::vector<double> pct_;
    std::vector<ReferenceCurve> curves_;
    std::vector<std::string> ignored_;
    const ReferenceCurve* find(const std::string& variable) const;
};

class EmgData {
public:
    enum class Kind { Envelope, OnOff };

    static EmgData loadEnvelopes(const std::string& path);
    static EmgData loadOnOff(const std::string& path);
    static EmgData fromTable(const Table& table, Kind kind);

    Kind kind() const { return kind_; }
    const std::string& file() const { return file_; }
    const std::vector<std::string>& comments() const { return comments_; }
    const std::vector<double>& pctStride() const { return pct_; }
    // Muscle names as written (without a "_mean" suffix), in file order.
    const std::vector<std::string>& muscles() const { return muscles_; }
    bool has(const std::string& muscle) const;
    // InputError(file, header line, muscle, "no such muscle ...") if absent.
    const std::vector<double>& curve(const std::string& muscle) const;

private:
    Kind kind_ = Kind::Envelope;
    std::string file_;
    int header_line_ = 0;
    std::vector<std::string> comments_;
    std::vector<double> pct_;
    std::vector<std::string> muscles_;
    std::vector<std::vector<double>> curves_;
    int find(const std::string& muscle) const;
};

}  // namespace stride
