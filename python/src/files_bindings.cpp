// Reading result files: YAML as Python data, CSV and .sto tables as arrays.
#include "bindings.h"
#include "convert.h"

namespace stride::python {

void bindFiles(py::module_& m) {
    m.def("load_yaml", [](py::object path) { return toPython(Config::loadFile(pathOf(path)).node()); },
          py::arg("path"), "a YAML file (best.yaml, summary.yaml, a model, ...) as Python data");
    m.def("read_table", [](py::object path) { return toPython(readTable(pathOf(path))); }, py::arg("path"),
          "a CSV or .sto/.mot file as (names, array, name, comments)");
    m.def("write_table", [](const std::vector<std::string>& names, py::array_t<double, py::array::c_style |
                                                                                        py::array::forcecast> a,
                            py::object path, const std::string& name) {
        if (a.ndim() != 2 || a.shape(1) != static_cast<py::ssize_t>(names.size()))
            throw py::value_error("the array needs one column per name");
        Table t;
        t.name = name;
        t.columns = names;
        for (py::ssize_t r = 0; r < a.shape(0); ++r)
            t.rows.emplace_back(a.data() + r * a.shape(1), a.data() + (r + 1) * a.shape(1));
        writeTable(t, pathOf(path));
    }, py::arg("names"), py::arg("data"), py::arg("path"), py::arg("name") = "");
}

}  // namespace stride::python
