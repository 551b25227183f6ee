#include "common/run_directory.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/input_error.h"

namespace stride {

namespace fs = std::filesystem;

const char* const kIncompleteMarker = "INCOMPLETE";

namespace {

bool isStaleTemporary(const std::string& name) {
    return name.size() > 1 && name[0] == '.' &&
           (name.find(".tmp.") != std::string::npos || name.rfind(".stride-write-check", 0) == 0);
}

// Removal of the previous run's files; a failure is a failed write (exit 1).
void removeOrFail(const fs::path& p) {
    std::error_code ec;
    fs::remove_all(p, ec);
    if (ec) throw FileWriteError(p.string(), "cannot remove the previous run's file: " + ec.message());
}

}  // namespace

bool isIncompleteRun(const std::string& dir) {
    std::error_code ec;
    return fs::exists(fs::path(dir) / kIncompleteMarker, ec);
}

void checkRunDirectory(const std::string& dir, bool force, bool resume) {
    std::error_code ec;
    const fs::file_status st = fs::status(dir, ec);
    if (!fs::exists(st)) return;
    if (!fs::is_directory(st))
        throw InputError("command line", 0, "-o", "'" + dir + "' exists and is not a directory");
    if (force || resume) return;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        throw InputError("command line", 0, "-o",
                         "'" + dir + "' already holds a run (" + name +
                             (isIncompleteRun(dir) ? ", an incomplete one" : "") +
                             "); give --force to replace it" +
                             " (or, for stride optimize, --resume to continue it), or choose another directory");
    }
}

bool makeWritableDirectory(const std::string& dir) {
    std::error_code ec;
    const bool created = !fs::exists(dir, ec);
    std::string partial;
    for (std::size_t i = 0; i <= dir.size(); ++i) {
        if (i == dir.size() || dir[i] == '/') {
            if (!partial.empty() && ::mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST)
                throw FileWriteError(partial, std::string("cannot create directory: ") + std::strerror(errno));
        }
        if (i < dir.size()) partial += dir[i];
    }
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) throw FileWriteError(dir, "not a directory");
    // Write a probe file the way every result file is written (temporary,
    // fsync, rename) and remove it. access(W_OK) would not do: it says yes to
    // root in a read-only folder and to anyone on a full file system. The
    // probe is a few blocks, so a file system without room for them fails here.
    const std::string probe = (dir.back() == '/' ? dir : dir + "/") + ".stride-write-check";
    try {
        writeFileAtomically(probe, std::string(16384, '\n'));
    } catch (const FileWriteError& e) {
        if (created) ::rmdir(dir.c_str());
        throw FileWriteError(dir, std::string("output directory is not writable (") + e.what() + ")");
    }
    ::unlink(probe.c_str());
    return created;
}

void removeStaleTemporaries(const std::string& dir) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (isStaleTemporary(name)) fs::remove(entry.path(), ec);
    }
}

const std::vector<std::string> kSimulationFiles = {"states.sto", "outputs.sto", "stride.csv", "summary.yaml"};

RunDirectory::RunDirectory(std::string dir, std::vector<std::string> runFiles, bool resume)
    : dir_(std::move(dir)), runFiles_(std::move(runFiles)), resume_(resume) {}

void RunDirectory::begin() {
    uncaught_ = std::uncaught_exceptions();
    created_ = makeWritableDirectory(dir_);
    hadMarker_ = isIncompleteRun(dir_);
    begun_ = true;
    removeStaleTemporaries(dir_);
    std::error_code ec;
    writeFileAtomically(dir_ + "/" + kIncompleteMarker,
                        "This run has not finished (it is running, failed or was stopped); its files are not one "
                        "whole run.\nstride optimize --resume continues an optimization; --force replaces the run.\n");
    if (resume_) return;
    for (const auto& f : runFiles_) {
        if (!f.empty() && f.back() == '*') {  // a prefix: folders such as attempt_0, attempt_1
            const std::string prefix = f.substr(0, f.size() - 1);
            for (const auto& entry : fs::directory_iterator(dir_, ec))
                if (entry.path().filename().string().rfind(prefix, 0) == 0) removeOrFail(entry.path());
        } else if (fs::exists(fs::path(dir_) / f, ec)) {
            removeOrFail(fs::path(dir_) / f);
        }
    }
}

void RunDirectory::finish() {
    if (::unlink((dir_ + "/" + kIncompleteMarker).c_str()) != 0 && errno != ENOENT)
        throw FileWriteError(dir_ + "/" + kIncompleteMarker, std::string("cannot remove: ") + std::strerror(errno));
    finished_ = true;
}

void RunDirectory::abandon() {
    if (!begun_ || finished_) return;
    std::error_code ec;
    if (!hadMarker_) fs::remove(fs::path(dir_) / kIncompleteMarker, ec);
    if (created_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
    finished_ = true;
}

RunDirectory::~RunDirectory() {
    if (!begun_ || finished_ || std::uncaught_exceptions() <= uncaught_) return;
    // Unwinding before anything was written (an input error found late, or a
    // failure before the first file): a directory begin() created and that
    // holds only the marker is removed again.
    std::error_code ec;
    if (!created_) return;
    bool onlyMarker = true;
    for (const auto& entry : fs::directory_iterator(dir_, ec))
        if (entry.path().filename() != kIncompleteMarker) onlyMarker = false;
    if (onlyMarker) {
        fs::remove(fs::path(dir_) / kIncompleteMarker, ec);
        fs::remove(dir_, ec);
    }
}

}  // namespace stride
