// Conversions between stride's C++ values and Python objects: YAML trees and
// Python data, tables and numpy arrays, summary.yaml and dicts.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "common/config.h"
#include "common/table.h"

namespace stride::python {

namespace py = pybind11;

// A YAML tree as Python data: maps -> dict, sequences -> list, plain scalars
// -> None, bool, int or float where they read as one, else str.
py::object toPython(const YAML::Node& node);
// Python data (dict, list, tuple, numpy array, str, bool, int, float, None)
// as a YAML tree; numbers keep every digit (shortest exact text).
YAML::Node toYaml(py::handle value);
// Python data (a dict) as a Config; `name` stands for the file in error messages.
Config toConfig(py::handle value, const std::string& name);
// A str or os.PathLike as a path string.
std::string pathOf(py::handle value);

// A table as (column names, rows x columns float64 array).
py::tuple toPython(const Table& table);
// A rows x columns array from column vectors of equal length.
py::array_t<double> columnsArray(const std::vector<std::vector<double>>& columns);

// A summary.yaml text as a dict (the same numbers the file holds).
py::dict summaryDict(const std::string& yamlText);

}  // namespace stride::python
