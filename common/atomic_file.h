// Writing a file so that a reader never sees it half-written: the bytes go to
// a temporary file in the same directory, are flushed and fsync'ed, and the
// temporary is renamed over the target (rename is atomic within a file
// system on POSIX). A crash leaves either the old file or the new one, never a
// mixture; at worst a stray ".<name>.tmp.XXXXXX" file is left behind.
//
// This is the one atomic writer of the project: tables (common/table.h),
// summaries and optimizer checkpoints should all go through it.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>

namespace stride {

// A file could not be written. what() names the path and the system's reason
// (for example "Permission denied", "No such file or directory").
class FileWriteError : public std::runtime_error {
public:
    FileWriteError(std::string path, const std::string& what);
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

// Replace (or create) `path` with `contents`, atomically. The parent directory
// must exist and be writable; it is not created. The new file gets the mode of
// the file it replaces, or 0644 for a new file. Throws FileWriteError; on error
// the target is unchanged and the temporary is removed.
// Safe to call from several threads or processes at once (each writer has its
// own temporary; the last rename wins).
void writeFileAtomically(const std::string& path, const std::string& contents);

// The whole content of a file. Throws InputError (common/input_error.h: file,
// line 0) if it cannot be opened or read, or if it is larger than `maxBytes`
// (refused before reading: inputs are parsed into far larger trees).
constexpr std::size_t kMaxTableBytes = std::size_t(256) << 20;  // CSV and .sto inputs: 256 MiB
std::string readWholeFile(const std::string& path, std::size_t maxBytes = kMaxTableBytes);

}  // namespace stride
