#include "common/input_error.h"

namespace stride {

namespace {
std::string format(const std::string& file, int line, const std::string& key,
                   const std::string& what) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (line > 0) s += ":" + std::to_string(line);
    s += ": ";
    if (!key.empty()) {
        if (key[0] == '-') s += "option '" + key + "': ";  // a command-line option
        else if (file == "command line") s += "'" + key + "': ";
        else s += "key '" + key + "': ";
    }
    return s + what;
}
}  // namespace

InputError::InputError(std::string file, int line, std::string key, const std::string& what)
    : std::runtime_error(format(file, line, key, what)),
      file_(std::move(file)), line_(line), key_(std::move(key)), reason_(what) {}

}  // namespace stride
