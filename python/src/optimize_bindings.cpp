// stride.optimize: an experiment file through the C++ job of `stride
// optimize` (the same files), with the GIL released while it runs.
#include <pybind11/stl.h>

#include <csignal>

#include "bindings.h"
#include "common/option_parser.h"
#include "optimize/optimize_job.h"

namespace stride::python {

void bindOptimize(py::module_& m) {
    m.def("optimize", [](const std::string& experiment, const std::string& outDir, int threads,
                         std::int64_t budget, double seconds, bool resume, bool quiet,
                         const std::vector<std::string>& variants) {
        OptimizeJobOptions o;
        o.experimentFile = experiment;
        o.outDir = outDir;
        o.threads = threads;
        o.maxEvaluations = budget;
        o.maxSeconds = seconds;
        o.resume = resume;
        o.quiet = quiet;
        o.variants = variants;
        if (threads < 0 || threads > kMaxThreads)  // the command line's bound (common/option_parser.h)
            throw InputError("", 0, "threads", "must lie in [0, " + std::to_string(kMaxThreads) + "]");
        // The job handles SIGINT/SIGTERM itself (it stops at the next batch and
        // keeps the checkpoint); Python's handlers come back afterwards.
        struct sigaction oldInt {}, oldTerm {};
        sigaction(SIGINT, nullptr, &oldInt);
        sigaction(SIGTERM, nullptr, &oldTerm);
        int status = 0;
        {
            py::gil_scoped_release release;
            try {
                status = runOptimizeJob(o);
            } catch (...) {
                sigaction(SIGINT, &oldInt, nullptr);
                sigaction(SIGTERM, &oldTerm, nullptr);
                throw;
            }
        }
        sigaction(SIGINT, &oldInt, nullptr);
        sigaction(SIGTERM, &oldTerm, nullptr);
        if (status != 0) {  // interrupted: the checkpoint resumes it (resume=True)
            PyErr_SetNone(PyExc_KeyboardInterrupt);
            throw py::error_already_set();
        }
        return status;
    }, py::arg("experiment"), py::arg("out_dir"), py::arg("threads") = 0, py::arg("budget") = -1,
       py::arg("seconds") = -1.0, py::arg("resume") = false, py::arg("quiet") = false,
       py::arg("variants") = std::vector<std::string>{});
}

}  // namespace stride::python
