// stride compare DIR... [--csv]: one table of several runs' summaries
// (summary.yaml of `stride simulate` or `stride optimize`), as text or CSV.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/commands.h"

#include "common/option_parser.h"
#include "common/config.h"
#include "common/input_error.h"

namespace {


struct Column {
    std::string header;  // CSV name, e.g. speed_m_per_s
    std::string key;     // path in summary.yaml, dots between levels
    double scale = 1;    // e.g. 100 for fractions shown in %
    const char* format = "%.3f";
};

const std::vector<Column>& fixedColumns() {
    static const std::vector<Column> c = {
        {"speed_m_per_s", "speed_m_per_s"},
        {"stride_length_m", "stride_length_m"},
        {"stride_frequency_hz", "stride_frequency_hz"},
        {"stance_pct", "stance_fraction", 100, "%.1f"},
        {"flight_pct", "flight_fraction", 100, "%.1f"},
        {"cot_j_per_m_kg", "cot_j_per_m_kg", 1, "%.2f"},
        {"peak_vgrf_bw", "peak_vgrf_bw", 1, "%.2f"},
        {"rmse_sd_mean", "rmse_sd.mean", 1, "%.2f"},
        {"evaluations", "optimization.evaluations", 1, "%.0f"},
    };
    return c;
}

// The number at a dotted key; NaN when absent or not a number (.nan too).
double lookup(const YAML::Node& root, const std::string& key) {
    YAML::Node n = YAML::Clone(root);
    std::stringstream parts(key);
    for (std::string part; std::getline(parts, part, '.');) {
        if (!n.IsMap() || !n[part]) return NAN;
        n = n[part];
    }
    if (!n.IsScalar()) return NAN;
    try {
        return n.as<double>();
    } catch (const YAML::Exception&) {
        return NAN;
    }
}

std::string cell(double v, const char* format) {
    if (!std::isfinite(v)) return "";
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

}  // namespace

int compareCommand(const std::vector<std::string>& args) {
    bool csv = false;
    std::vector<std::string> inputs;
    stride::OptionParser p("compare", "One table of several runs' summaries: speed, stride, stance, CoT, peak GRF, "
                                      "criteria, RMSE, evaluations.");
    p.rest("DIR|SUMMARY.yaml", "run directories or summary files", &inputs);
    p.flag("--csv", "CSV instead of a text table", &csv);
    if (!p.parse(args)) return 0;
    namespace fs = std::filesystem;
    struct Run {
        std::string name, status;
        YAML::Node summary;
    };
    std::vector<Run> runs;
    std::vector<std::string> criteria;  // union, in order of first appearance
    for (const auto& in : inputs) {
        const fs::path file = fs::is_directory(in) ? fs::path(in) / "summary.yaml" : fs::path(in);
        if (!fs::exists(file)) throw stride::InputError(in, 0, "", "no summary.yaml (run stride simulate or optimize)");
        const stride::Config c = stride::Config::loadFile(file.string());
        if (!c.isMap()) c.fail("a summary must be a map");
        Run r;
        r.name = fs::is_directory(in) ? fs::path(in).lexically_normal().filename().string() : file.stem().string();
        if (r.name.empty()) r.name = fs::path(in).lexically_normal().parent_path().filename().string();
        r.status = c.string("status", "?");
        r.summary = c.node();
        if (c.has("criteria") && c["criteria"].isMap())
            for (const auto& k : c["criteria"].keys())
                if (std::find(criteria.begin(), criteria.end(), k) == criteria.end()) criteria.push_back(k);
        runs.push_back(std::move(r));
    }
    std::vector<Column> columns = fixedColumns();
    for (const auto& k : criteria) columns.insert(columns.end() - 2, Column{k, "criteria." + k, 1, "%.4g"});

    std::vector<std::vector<std::string>> table;
    std::vector<std::string> header = {"run", "status"};
    for (const auto& c : columns) header.push_back(c.header);
    table.push_back(header);
    for (const Run& r : runs) {
        std::vector<std::string> row = {r.name, r.status};
        for (const auto& c : columns) row.push_back(cell(c.scale * lookup(r.summary, c.key), c.format));
        table.push_back(row);
    }
    if (csv) {
        for (const auto& row : table) {
            for (std::size_t i = 0; i < row.size(); ++i) std::cout << (i ? "," : "") << row[i];
            std::cout << "\n";
        }
        return 0;
    }
    std::vector<std::size_t> width(header.size(), 0);
    for (const auto& row : table)
        for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
    for (const auto& row : table) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            const std::string pad(width[i] - row[i].size(), ' ');
            std::cout << (i ? "  " : "") << (i < 2 ? row[i] + pad : pad + row[i]);
        }
        std::cout << "\n";
    }
    std::cout << "(stance and flight in % of the stride; empty: not measured, e.g. a run that fell)\n";
    return 0;
}
