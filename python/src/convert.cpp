#include "convert.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace stride::python {

namespace {

py::object scalarToPython(const YAML::Node& node) {
    const std::string& text = node.Scalar();
    if (node.Tag() == "!") return py::str(text);  // quoted: a string whatever it reads as
    if (text == "~" || text == "null" || text == "Null" || text == "NULL" || text.empty()) return py::none();
    if (text == "true" || text == "True" || text == "TRUE") return py::bool_(true);
    if (text == "false" || text == "False" || text == "FALSE") return py::bool_(false);
    char* end = nullptr;
    errno = 0;
    const long long i = std::strtoll(text.c_str(), &end, 10);
    if (end == text.c_str() + text.size() && errno == 0) return py::int_(i);
    double d = 0;
    if (parseNumber(text, d)) return py::float_(d);
    return py::str(text);
}

}  // namespace

py::object toPython(const YAML::Node& node) {
    switch (node.Type()) {
        case YAML::NodeType::Map: {
            py::dict d;
            for (const auto& kv : node) d[py::str(kv.first.Scalar())] = toPython(kv.second);
            return std::move(d);
        }
        case YAML::NodeType::Sequence: {
            py::list l;
            for (const auto& v : node) l.append(toPython(v));
            return std::move(l);
        }
        case YAML::NodeType::Scalar:
            return scalarToPython(node);
        default:
            return py::none();
    }
}

YAML::Node toYaml(py::handle value) {
    if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
    if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
    if (py::isinstance<py::int_>(value)) return YAML::Node(py::str(value).cast<std::string>());
    if (py::isinstance<py::float_>(value)) return YAML::Node(formatNumber(value.cast<double>()));
    if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
    if (py::isinstance<py::dict>(value)) {
        YAML::Node n(YAML::NodeType::Map);
        for (const auto& kv : value.cast<py::dict>()) n[py::str(kv.first).cast<std::string>()] = toYaml(kv.second);
        return n;
    }
    if (py::isinstance<py::array>(value) || py::hasattr(value, "tolist"))  // numpy arrays and scalars
        return toYaml(value.attr("tolist")());
    if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
        YAML::Node n(YAML::NodeType::Sequence);
        for (const auto& v : value) n.push_back(toYaml(v));
        return n;
    }
    if (py::hasattr(value, "__float__")) return YAML::Node(formatNumber(value.cast<double>()));
    throw py::type_error("cannot write a " + py::str(value.get_type()).cast<std::string>() + " as YAML");
}

Config toConfig(py::handle value, const std::string& name) {
    YAML::Emitter out;
    out << toYaml(value);
    return Config::loadString(out.c_str(), name);
}

std::string pathOf(py::handle value) {
    return py::str(py::module_::import("os").attr("fspath")(value)).cast<std::string>();
}

py::array_t<double> columnsArray(const std::vector<std::vector<double>>& columns) {
    const py::ssize_t cols = static_cast<py::ssize_t>(columns.size());
    const py::ssize_t rows = cols ? static_cast<py::ssize_t>(columns[0].size()) : 0;
    py::array_t<double> a({rows, cols});
    double* p = a.mutable_data();
    for (py::ssize_t c = 0; c < cols; ++c)
        for (py::ssize_t r = 0; r < rows; ++r) p[r * cols + c] = columns[c][r];
    return a;
}

py::tuple toPython(const Table& table) {
    const py::ssize_t rows = static_cast<py::ssize_t>(table.numRows());
    const py::ssize_t cols = static_cast<py::ssize_t>(table.numColumns());
    py::array_t<double> a({rows, cols});
    double* p = a.mutable_data();
    for (py::ssize_t r = 0; r < rows; ++r)
        std::memcpy(p + r * cols, table.rows[r].data(), sizeof(double) * cols);
    py::list names;
    for (const auto& c : table.columns) names.append(c);
    py::list comments;
    for (const auto& c : table.comments) comments.append(c);
    return py::make_tuple(names, a, table.name, comments);
}

py::dict summaryDict(const std::string& yamlText) {
    return toPython(Config::loadString(yamlText, "summary.yaml").node()).cast<py::dict>();
}

}  // namespace stride::python
