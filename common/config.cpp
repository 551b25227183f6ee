#include "common/config.h"

#include "common/atomic_file.h"

#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace stride {

namespace {
int markLine(const YAML::Node& n) {
    if (!n.IsDefined()) return 0;
    const YAML::Mark m = n.Mark();
    return m.line >= 0 ? m.line + 1 : 0;
}

bool isMarker(const std::string& line, const char* marker) {
    return line.compare(0, 3, marker) == 0 &&
           (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
}

// A second YAML document ("---" after content or a second "---", or anything
// but comments after "..."): yaml-cpp's Load reads the first and ignores the
// rest. A document marker is only a marker at the start of a line, and YAML
// allows none inside a scalar there, so the text tells.
void rejectSecondDocument(const std::string& text, const std::string& name) {
    bool content = false, started = false, ended = false;
    int lineNo = 0;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        ++lineNo;
        const auto first = line.find_first_not_of(" \t\r");
        const bool blank = first == std::string::npos || line[first] == '#';
        if (isMarker(line, "---")) {
            if (content || started || ended)
                throw InputError(name, lineNo, "", "a second YAML document ('---'): give one document per file");
            started = true;
            const auto rest = line.find_first_not_of(" \t\r", 3);
            content = rest != std::string::npos && line[rest] != '#';
        } else if (isMarker(line, "...")) {
            ended = true;
        } else if (!blank && line[0] != '%') {
            if (ended)
                throw InputError(name, lineNo, "", "text after the end of the YAML document ('...'): give one "
                                                   "document per file");
            content = true;
        }
    }
}

// Every map of the tree: a key given twice is an error (yaml-cpp keeps both
// and lookups find the first, so `mass: 2.9` then `mass: -5` would silently
// use 2.9). Aliases are followed, with a cap on the nodes visited so that
// nested aliases cannot expand without bound.
struct TreeCheck {
    const std::string& name;
    std::size_t visited = 0;
    static constexpr std::size_t kMaxNodes = 1000000;
    static constexpr int kMaxDepth = 500;

    static std::string shortened(const std::string& path) {
        return path.size() > 120 ? path.substr(0, 120) + "..." : path;
    }
    void visit(const YAML::Node& n, const std::string& path, int depth) {
        if (++visited > kMaxNodes)
            throw InputError(name, markLine(n), shortened(path),
                             "the document expands (through aliases) to more than " + std::to_string(kMaxNodes) +
                                 " nodes");
        if (depth > kMaxDepth)  // (an anchor that contains its own alias, too)
            throw InputError(name, markLine(n), shortened(path),
                             "nested deeper than " + std::to_string(kMaxDepth) + " levels");
        if (n.IsMap()) {
            std::map<std::string, int> seen;
            for (const auto& kv : n) {
                const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
                const std::string childPath = path.empty() ? key : path + "." + key;
                if (kv.first.IsScalar()) {
                    const auto [it, fresh] = seen.emplace(key, markLine(kv.first));
                    if (!fresh)
                        throw InputError(name, markLine(kv.first), childPath,
                                         "duplicate key (first given at line " + std::to_string(it->second) + ")");
                }
                visit(kv.second, childPath, depth + 1);
            }
        } else if (n.IsSequence()) {
            std::size_t i = 0;
            for (const auto& item : n) visit(item, path + "[" + std::to_string(i++) + "]", depth + 1);
        }
    }
};
}  // namespace

Config::Config(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)),
      line_(markLine(node_)) {}

Config Config::loadString(const std::string& text, const std::string& name) {
    auto file = std::make_shared<const std::string>(name);
    if (text.size() > kMaxFileBytes)
        throw InputError(name, 0, "", "the text is " + std::to_string(text.size()) +
                                          " bytes; input files are limited to 16 MiB");
    rejectSecondDocument(text, name);
    try {
        YAML::Node root = YAML::Load(text);
        if (!root.IsMap()) {
            throw InputError(name, root.IsDefined() ? markLine(root) : 1, "",
                             "the document must be a map of keys");
        }
        TreeCheck{name}.visit(root, "", 0);
        return Config(root, file, "");
    } catch (const YAML::Exception& e) {
        throw InputError(name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                         "YAML syntax error: " + e.msg);
    }
}

Config Config::loadFile(const std::string& path) {
    // readWholeFile names the system's reason, refuses a directory (which
    // std::ifstream would "open" and read as an empty document) and a file
    // over the limit before reading it (parsing would take gigabytes first).
    return loadString(readWholeFile(path, kMaxFileBytes), path);
}

int Config::line() const { return line_; }

std::string Config::childPath(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
}

Config Config::withDefaults(const Config& entry, const Config& defaults) {
    Config c = entry;
    c.defaults_ = std::make_shared<const Config>(defaults);
    return c;
}

bool Config::has(const std::string& key) const {
    if (!node_.IsMap()) return false;
    // Read through a const node: a non-const operator[] would add the key.
    const YAML::Node& self = node_;
    const YAML::Node c = self[key];
    if (c.IsDefined() && !c.IsNull()) return true;
    return defaults_ && defaults_->has(key);
}

Config Config::operator[](const std::string& key) const {
    if (!node_.IsMap()) fail("expected a map with key '" + key + "'");
    const YAML::Node& self = node_;
    const YAML::Node c = self[key];
    if (!c.IsDefined() || c.IsNull()) {
        if (defaults_ && defaults_->has(key)) return (*defaults_)[key];
        throw InputError(*file_, line_, childPath(key), "missing key");
    }
    return Config(c, file_, childPath(key));
}

Config Config::at(std::size_t i) const {
    if (!node_.IsSequence()) fail("expected a list");
    if (i >= node_.size()) fail("list has no element " + std::to_string(i));
    Config c(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
    if (c.line_ == 0) c.line_ = line_;
    return c;
}

std::size_t Config::size() const {
    if (!node_.IsSequence() && !node_.IsMap()) fail("expected a list or a map");
    if (defaults_ && node_.IsMap()) return keys().size();
    return node_.size();
}

std::vector<std::string> Config::keys() const {
    if (!node_.IsMap()) fail("expected a map");
    std::vector<std::string> out;
    for (const auto& kv : node_) {
        try {
            out.push_back(kv.first.as<std::string>());
        } catch (const YAML::Exception&) {
            throw InputError(*file_, markLine(kv.first), path_, "a key must be a plain string");
        }
    }
    if (defaults_) {
        const std::set<std::string> own(out.begin(), out.end());
        for (const auto& k : defaults_->keys())
            if (!own.count(k)) out.push_back(k);
    }
    return out;
}

double Config::asNumber() const {
    if (!node_.IsScalar()) fail("expected a number");
    const std::string s = node_.Scalar();
    double v = 0;
    // yaml-cpp accepts ".nan"/".inf": read, then reject non-finite values explicitly.
    try {
        v = node_.as<double>();
    } catch (const YAML::Exception&) {
        fail("expected a number, found '" + s + "'");
    }
    if (!std::isfinite(v)) fail("expected a finite number, found '" + s + "'");
    return v;
}

long Config::asInt() const {
    const double v = asNumber();
    if (v != std::floor(v) || std::fabs(v) > 1e15)
        fail("expected an integer, found '" + node_.Scalar() + "'");
    return static_cast<long>(v);
}

bool Config::asBool() const {
    if (!node_.IsScalar()) fail("expected true or false");
    try {
        return node_.as<bool>();
    } catch (const YAML::Exception&) {
        fail("expected true or false, found '" + node_.Scalar() + "'");
    }
}

std::string Config::asString() const {
    if (!node_.IsScalar()) fail("expected a text value");
    return node_.Scalar();
}

std::vector<double> Config::asNumbers(std::size_t n) const {
    if (!node_.IsSequence()) fail("expected a list of numbers");
    if (n != 0 && node_.size() != n)
        fail("expected " + std::to_string(n) + " numbers, found " + std::to_string(node_.size()));
    std::vector<double> out;
    out.reserve(node_.size());
    for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i).asNumber());
    return out;
}

double Config::number(const std::string& key, double fallback) const {
    return has(key) ? number(key) : fallback;
}

double Config::positive(const std::string& key) const {
    const Config c = (*this)[key];
    const double v = c.asNumber();
    if (!(v > 0)) c.fail("must be positive, found " + c.node_.Scalar());
    return v;
}

double Config::nonNegative(const std::string& key) const {
    const Config c = (*this)[key];
    const double v = c.asNumber();
    if (v < 0) c.fail("must not be negative, found " + c.node_.Scalar());
    return v;
}

double Config::within(const std::string& key, const Bound& b) const {
    const Config c = (*this)[key];
    const double v = c.asNumber();
    if (!b.contains(v)) c.fail(b.violation(c.node_.Scalar()));
    return v;
}

double Config::inRange(const std::string& key, double lo, double hi) const {
    const Config c = (*this)[key];
    const double v = c.asNumber();
    if (v < lo || v > hi) {
        std::ostringstream os;
        os << "must lie in [" << lo << ", " << hi << "], found " << c.node_.Scalar();
        c.fail(os.str());
    }
    return v;
}

long Config::integer(const std::string& key, long fallback) const {
    return has(key) ? integer(key) : fallback;
}

std::string Config::string(const std::string& key, const std::string& fallback) const {
    return has(key) ? string(key) : fallback;
}

bool Config::boolean(const std::string& key, bool fallback) const {
    return has(key) ? boolean(key) : fallback;
}

Config Config::derived(YAML::Node node, const std::string& path) const {
    Config c(std::move(node), file_, path);
    if (c.line_ == 0) c.line_ = line_;
    return c;
}

void Config::allowOnly(const std::vector<std::string>& allowed) const {
    if (!node_.IsMap()) fail("expected a map");
    for (const auto& kv : node_) {
        const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
        bool ok = false;
        for (const auto& a : allowed) ok = ok || (a == k);
        if (!ok) {
            std::string list;
            for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
            throw InputError(*file_, markLine(kv.first), childPath(k),
                             "unknown key (allowed here: " + list + ")");
        }
    }
    if (defaults_) defaults_->allowOnly(allowed);
}

void Config::fail(const std::string& what) const {
    throw InputError(*file_, line_, path_, what);
}

void Config::failAt(const std::string& key, const std::string& what) const {
    if (has(key)) (*this)[key].fail(what);
    throw InputError(*file_, line_, childPath(key), what);
}

}  // namespace stride
