#include "opensim_export/xml_writer.h"

#include <charconv>
#include <cmath>

namespace stride::opensim {

void XmlWriter::open(const std::string& tag, const std::string& name, const std::string& attrs) {
    indent();
    out_ << "<" << tag;
    if (!name.empty()) out_ << " name=\"" << escape(name) << "\"";
    if (!attrs.empty()) out_ << " " << attrs;
    out_ << ">\n";
    stack_.push_back(tag);
}

void XmlWriter::close() {
    const std::string tag = stack_.back();
    stack_.pop_back();
    indent();
    out_ << "</" << tag << ">\n";
}

void XmlWriter::leaf(const std::string& tag, const std::string& text) {
    indent();
    out_ << "<" << tag << ">" << escape(text) << "</" << tag << ">\n";
}

void XmlWriter::leaf(const std::string& tag, double value) { leaf(tag, number(value)); }

void XmlWriter::leaf(const std::string& tag, const std::vector<double>& values) {
    std::string text;
    for (double v : values) text += (text.empty() ? "" : " ") + number(v);
    leaf(tag, text);
}

void XmlWriter::comment(const std::string& text) {
    indent();
    std::string t = text;  // "--" may not appear inside a comment
    for (std::size_t p; (p = t.find("--")) != std::string::npos;) t.replace(p, 2, "- -");
    out_ << "<!-- " << t << " -->\n";
}

std::string XmlWriter::escape(const std::string& text) {
    std::string o;
    for (char c : text) {
        switch (c) {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            default: o += c;
        }
    }
    return o;
}

std::string XmlWriter::number(double v) {
    if (!std::isfinite(v)) return v != v ? "NaN" : (v > 0 ? "Inf" : "-Inf");
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

}  // namespace stride::opensim
