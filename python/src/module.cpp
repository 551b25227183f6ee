// The compiled part of the `stride` Python package (python/stride/ wraps it).
#include "bindings.h"
#include "common/input_error.h"
#include "common/atomic_file.h"

namespace stride::python {
void bindStepView(py::module_& m);

void bindErrors(py::module_& m) {
    // stride.InputError (a ValueError) carries file, line, key and reason;
    // its text is the command's "FILE:LINE: key 'KEY': REASON".
    static py::object inputError = py::exception<InputError>(m, "InputError", PyExc_ValueError);
    static py::object writeError = py::exception<FileWriteError>(m, "FileWriteError", PyExc_OSError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            py::object err = inputError(e.what());
            err.attr("file") = e.file();
            err.attr("line") = e.line();
            err.attr("key") = e.key();
            err.attr("reason") = e.reason();
            PyErr_SetObject(inputError.ptr(), err.ptr());
        } catch (const FileWriteError& e) {
            PyErr_SetString(writeError.ptr(), e.what());
        }
    });
}

}  // namespace stride::python

PYBIND11_MODULE(_core, m) {
    namespace sp = stride::python;
    m.doc() = "stride's C++ libraries (use the `stride` package)";
    sp::bindErrors(m);
    sp::bindModel(m);
    sp::bindSimulate(m);
    sp::bindStepper(m);
    sp::bindOptimize(m);
    sp::bindFiles(m);
    sp::bindStepView(m);
    sp::registerPythonCostTerm();
}
