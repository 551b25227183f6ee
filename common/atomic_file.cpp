#include "common/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/input_error.h"

namespace stride {

FileWriteError::FileWriteError(std::string path, const std::string& what)
    : std::runtime_error("cannot write '" + path + "': " + what), path_(std::move(path)) {}

namespace {

std::string directoryOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

std::string baseNameOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string systemReason(int err) { return std::strerror(err); }

// Removes the temporary unless released (after a successful rename).
class TemporaryFile {
public:
    explicit TemporaryFile(std::string name) : name_(std::move(name)) {}
    ~TemporaryFile() {
        if (fd_ >= 0) ::close(fd_);
        if (!name_.empty()) ::unlink(name_.c_str());
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;

    void release() { name_.clear(); }

    int fd_ = -1;
    std::string name_;
    std::vector<char> buffer_;  // mkstemp's template, rewritten in place
};

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& contents) {
    if (path.empty()) throw FileWriteError(path, "empty file name");
    const std::string dir = directoryOf(path);
    const std::string base = baseNameOf(path);
    if (base.empty()) throw FileWriteError(path, "the path names a directory");

    struct stat dirInfo {};
    if (::stat(dir.c_str(), &dirInfo) != 0)
        throw FileWriteError(path, "directory '" + dir + "': " + systemReason(errno));
    if (!S_ISDIR(dirInfo.st_mode)) throw FileWriteError(path, "'" + dir + "' is not a directory");

    // Hidden temporary in the same directory, so that rename stays on one file
    // system; mkstemp makes the name unique across threads and processes.
    std::string pattern = (dir == "/" ? std::string("/") : dir + "/") + "." + base + ".tmp.XXXXXX";
    TemporaryFile tmp("");
    tmp.buffer_.assign(pattern.begin(), pattern.end());
    tmp.buffer_.push_back('\0');
    tmp.fd_ = ::mkstemp(tmp.buffer_.data());
    if (tmp.fd_ < 0)
        throw FileWriteError(path, "cannot create a file in directory '" + dir +
                                       "': " + systemReason(errno));
    tmp.name_ = tmp.buffer_.data();

    const char* p = contents.data();
    std::size_t left = contents.size();
    while (left > 0) {
        const ssize_t n = ::write(tmp.fd_, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw FileWriteError(path, "write failed: " + systemReason(errno));
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }

    // mkstemp creates mode 0600; keep the mode of the file being replaced.
    struct stat oldInfo {};
    const mode_t mode = (::stat(path.c_str(), &oldInfo) == 0) ? (oldInfo.st_mode & 07777) : 0644;
    if (::fchmod(tmp.fd_, mode) != 0)
        throw FileWriteError(path, "chmod failed: " + systemReason(errno));
    if (::fsync(tmp.fd_) != 0) throw FileWriteError(path, "fsync failed: " + systemReason(errno));
    const int fd = tmp.fd_;
    tmp.fd_ = -1;
    if (::close(fd) != 0) throw FileWriteError(path, "close failed: " + systemReason(errno));

    if (::rename(tmp.name_.c_str(), path.c_str()) != 0)
        throw FileWriteError(path, "rename failed: " + systemReason(errno));
    tmp.release();

    // Make the rename itself durable. Failure here does not undo the write
    // (some file systems refuse fsync on directories), so it is not an error.
    const int dirFd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (dirFd >= 0) {
        (void)::fsync(dirFd);
        ::close(dirFd);
    }
}

std::string readWholeFile(const std::string& path, std::size_t maxBytes) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0)
        throw InputError(path, 0, "", "cannot open file: " + systemReason(errno));
    if (S_ISDIR(info.st_mode)) throw InputError(path, 0, "", "is a directory, not a file");
    if (S_ISREG(info.st_mode) && static_cast<std::size_t>(info.st_size) > maxBytes)
        throw InputError(path, 0, "", "the file is " + std::to_string(info.st_size) + " bytes; this input is limited to " +
                                          std::to_string(maxBytes >> 20) + " MiB");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "", "cannot open file: " + systemReason(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw InputError(path, 0, "", "read error");
    return ss.str();
}

}  // namespace stride
