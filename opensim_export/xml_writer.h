// A minimal indenting XML writer for the OpenSim files (elements with text or
// children, escaped text); it writes, it never parses.
#pragma once
#include <sstream>
#include <string>
#include <vector>

namespace stride::opensim {

class XmlWriter {
public:
    XmlWriter() { out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"; }
    // <tag name="...">; `name` empty: no attribute. `attrs` is written verbatim
    // after the name (e.g. `Version="40000"`).
    void open(const std::string& tag, const std::string& name = "", const std::string& attrs = "");
    void close();
    void leaf(const std::string& tag, const std::string& text);  // <tag>text</tag>
    void leaf(const std::string& tag, double value);
    void leaf(const std::string& tag, const std::vector<double>& values);  // space-separated
    void comment(const std::string& text);
    std::string str() const { return out_.str(); }
    static std::string escape(const std::string& text);
    static std::string number(double v);  // shortest exact form

private:
    std::ostringstream out_;
    std::vector<std::string> stack_;
    void indent() { out_ << std::string(2 * stack_.size(), ' '); }
};

}  // namespace stride::opensim
