// A run's output directory: one whole run, or clearly incomplete.
//
//   checkRunDirectory(dir, force, resume)  before any work: a directory that
//       already holds files (a previous run) is an input error unless --force
//       (replace it) or --resume (continue it) is given.
//   RunDirectory run(dir, opts); run.begin();  creates DIR (and parents),
//       checks that it is writable (a probe file), removes stale temporaries
//       of killed writes (".NAME.tmp.*"), writes DIR/INCOMPLETE and, unless
//       resuming, removes the previous run's files: those the command writes
//       (`runFiles`; "attempt_*" names folders by prefix), nothing else;
//   run.finish();  removes INCOMPLETE once every file is written.
//
// If an exception ends the command after begin() before any file was
// written (bad input found late, for example), the destructor removes the
// directory again when begin() created it, so it leaves no empty directory.
// Any later failure leaves INCOMPLETE in place: a reader (and `stride
// compare`) sees that the run is not whole.
#pragma once
#include <string>
#include <vector>

namespace stride {

// The marker's file name, and whether `dir` holds one.
extern const char* const kIncompleteMarker;
bool isIncompleteRun(const std::string& dir);

// InputError (naming the directory and the way out) if `dir` exists and holds
// anything but hidden files, unless `force` or `resume`; also if `dir` exists
// and is not a directory.
void checkRunDirectory(const std::string& dir, bool force, bool resume);

// Create `dir` and its parents; throws FileWriteError (path and the system's
// reason) if that fails or a probe file cannot be written into it. Returns
// whether `dir` itself was created.
bool makeWritableDirectory(const std::string& dir);

// Remove the temporaries of writes a kill interrupted (".NAME.tmp.XXXXXX",
// common/atomic_file.h) from `dir`; nothing else.
void removeStaleTemporaries(const std::string& dir);

// The files of one simulation (simulate/output_files.h).
extern const std::vector<std::string> kSimulationFiles;

class RunDirectory {
public:
    RunDirectory(std::string dir, std::vector<std::string> runFiles, bool resume);
    ~RunDirectory();
    RunDirectory(const RunDirectory&) = delete;
    RunDirectory& operator=(const RunDirectory&) = delete;

    void begin();
    void finish();
    // Bad input found after begin(): the marker goes again unless the
    // directory had one before (a refused --resume leaves the run as it was),
    // and so does the directory if begin() created it and it holds nothing.
    void abandon();
    const std::string& path() const { return dir_; }

private:
    std::string dir_;
    std::vector<std::string> runFiles_;
    bool resume_;
    bool created_ = false;
    bool begun_ = false;
    bool finished_ = false;
    bool hadMarker_ = false;
    int uncaught_ = 0;
};

}  // namespace stride
