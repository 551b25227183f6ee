#include "common/table.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>
#include <system_error>

#include "common/atomic_file.h"

namespace stride {

// ---------------------------------------------------------------- Table

int Table::findColumn(const std::string& column) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == column) return static_cast<int>(i);
    return -1;
}

std::size_t Table::columnIndex(const std::string& column) const {
    const int i = findColumn(column);
    if (i < 0) throw InputError(file, header_line, column, "missing column");
    return static_cast<std::size_t>(i);
}

std::vector<double> Table::column(const std::string& columnName) const {
    return column(columnIndex(columnName));
}

std::vector<double> Table::column(std::size_t index) const {
    if (index >= columns.size()) throw std::out_of_range("Table::column: index out of range");
    std::vector<double> v;
    v.reserve(rows.size());
    for (const auto& row : rows) v.push_back(row.at(index));
    return v;
}

int Table::lineOfRow(std::size_t r) const { return r < row_lines.size() ? row_lines[r] : 0; }

void Table::addColumn(const std::string& column, const std::vector<double>& values) {
    if (rows.empty() && columns.empty()) rows.resize(values.size());
    if (values.size() != rows.size())
        throw std::invalid_argument("Table::addColumn '" + column + "': " +
                                    std::to_string(values.size()) + " values for " +
                                    std::to_string(rows.size()) + " rows");
    columns.push_back(column);
    for (std::size_t r = 0; r < rows.size(); ++r) rows[r].push_back(values[r]);
}

void Table::addRow(const std::vector<double>& values) {
    if (values.size() != columns.size())
        throw std::invalid_argument("Table::addRow: " + std::to_string(values.size()) +
                                    " values for " + std::to_string(columns.size()) + " columns");
    rows.push_back(values);
}

// ---------------------------------------------------------------- numbers

std::string formatNumber(double x) {
    // Spelled out so that the text does not depend on the C library's choice
    // ("-nan" or "nan").
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, x);
    if (res.ec != std::errc()) throw std::runtime_error("formatNumber: to_chars failed");
    return std::string(buf, res.ptr);
}

namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return std::string();
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

}  // namespace

bool parseNumber(const std::string& text, double& out) {
    const std::string s = trim(text);
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (b != e && *b == '+') ++b;  // from_chars refuses a leading '+'
    if (b == e) return false;
    double v = 0.0;
    const auto res = std::from_chars(b, e, v);
    if (res.ec != std::errc() || res.ptr != e) return false;
    out = v;
    return true;
}

// ---------------------------------------------------------------- lines

namespace {

struct Line {
    int number;  // 1-based
    std::string text;  // without the line end
};

std::vector<Line> splitLines(const std::string& text) {
    std::vector<Line> lines;
    std::size_t pos = 0;
    int number = 0;
    while (pos < text.size()) {
        auto end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(pos, end - pos);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        lines.push_back({++number, std::move(line)});
        pos = end + 1;
    }
    return lines;
}

std::vector<std::string> splitOn(const std::string& s, char sep) {
    std::vector<std::string> cells;
    std::size_t pos = 0;
    while (true) {
        const auto end = s.find(sep, pos);
        cells.push_back(s.substr(pos, end == std::string::npos ? std::string::npos : end - pos));
        if (end == std::string::npos) break;
        pos = end + 1;
    }
    return cells;
}

std::vector<std::string> splitOnWhitespace(const std::string& s) {
    std::vector<std::string> cells;
    std::size_t pos = 0;
    while (true) {
        const auto b = s.find_first_not_of(" \t", pos);
        if (b == std::string::npos) break;
        const auto e = s.find_first_of(" \t", b);
        cells.push_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
        if (e == std::string::npos) break;
        pos = e;
    }
    return cells;
}

bool isBlank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }

bool isCommentLine(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");  // the blanks trim() and isBlank() skip
    return b != std::string::npos && s[b] == '#';
}

// "# text" -> "text": the '#' and at most one following space are markup.
std::string commentText(const std::string& s) {
    auto b = s.find('#') + 1;
    if (b < s.size() && s[b] == ' ') ++b;
    std::string t = s.substr(b);
    while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.pop_back();
    return t;
}

std::string commentLine(const std::string& text) {
    return text.empty() ? std::string("#") : "# " + text;
}

std::string unquote(const std::string& s) {
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
    return s;
}

void checkColumnNames(const Table& t, const std::string& file, int line) {
    std::set<std::string> seen;
    for (const auto& c : t.columns) {
        if (c.empty()) throw InputError(file, line, "", "empty column name");
        if (!seen.insert(c).second) throw InputError(file, line, c, "duplicate column name");
    }
}

// Parse the cells of one data row into `t`.
void appendRow(Table& t, const std::vector<std::string>& cells, const std::string& file, int line) {
    if (cells.size() != t.columns.size())
        throw InputError(file, line, "",
                         "ragged row: " + std::to_string(cells.size()) + " cells, the header has " +
                             std::to_string(t.columns.size()) + " columns");
    std::vector<double> row(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
        if (!parseNumber(cells[c], row[c]))
            throw InputError(file, line, t.columns[c],
                             "not a number: '" + trim(cells[c]) + "'");
    }
    t.rows.push_back(std::move(row));
    t.row_lines.push_back(line);
}

void checkRectangular(const Table& t, const char* who) {
    for (std::size_t r = 0; r < t.rows.size(); ++r)
        if (t.rows[r].size() != t.columns.size())
            throw std::invalid_argument(std::string(who) + ": row " + std::to_string(r) + " has " +
                                        std::to_string(t.rows[r].size()) + " values for " +
                                        std::to_string(t.columns.size()) + " columns");
}

void checkComments(const Table& t, const char* who) {
    for (const auto& c : t.comments)
        if (c.find_first_of("\r\n") != std::string::npos)
            throw std::invalid_argument(std::string(who) + ": a comment holds a line break");
}

bool endsWithIgnoringCase(const std::string& s, const std::string& suffix) {
    if (s.size() < suffix.size()) return false;
    for (std::size_t i = 0; i < suffix.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) !=
            std::tolower(static_cast<unsigned char>(suffix[i])))
            return false;
    return true;
}

}  // namespace

// ---------------------------------------------------------------- CSV

Table parseCsv(const std::string& text, const std::string& file) {
    Table t;
    t.file = file;
    bool haveHeader = false;
    // Spreadsheets may start a UTF-8 file with a byte-order mark.
    const bool bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0;
    for (const auto& line : splitLines(bom ? text.substr(3) : text)) {
        if (isBlank(line.text)) continue;
        if (isCommentLine(line.text)) {
            t.comments.push_back(commentText(line.text));
            continue;
        }
        auto cells = splitOn(line.text, ',');
        if (!haveHeader) {
            // Trimmed inside the quotes too, and of a byte-order mark there
            // (U+FEFF, a zero-width space): a name is what a write gives back.
            for (auto& c : cells) {
                std::string name = trim(unquote(trim(c)));
                while (name.compare(0, 3, "\xEF\xBB\xBF") == 0) name = trim(name.substr(3));
                t.columns.push_back(name);
            }
            t.header_line = line.number;
            checkColumnNames(t, file, line.number);
            haveHeader = true;
            continue;
        }
        appendRow(t, cells, file, line.number);
    }
    if (!haveHeader) throw InputError(file, 0, "", "no header line (the file is empty or all comments)");
    return t;
}

Table readCsv(const std::string& path) { return parseCsv(readWholeFile(path), path); }

std::string formatCsv(const Table& t) {
    checkRectangular(t, "formatCsv");
    checkComments(t, "formatCsv");
    for (const auto& c : t.columns)
        if (c.empty() || c.find_first_of(",\"\r\n") != std::string::npos)
            throw std::invalid_argument("formatCsv: column name '" + c +
                                        "' is empty or holds ',', '\"' or a line break");
    std::string out;
    for (const auto& c : t.comments) out += commentLine(c) + "\n";
    for (std::size_t i = 0; i < t.columns.size(); ++i) {
        if (i) out += ',';
        // Unquoted, a first name starting with '#' would read back as a comment.
        const bool quote = i == 0 && t.columns[i][0] == '#';
        out += quote ? '"' + t.columns[i] + '"' : t.columns[i];
    }
    out += '\n';
    for (const auto& row : t.rows) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            if (i) out += ',';
            out += formatNumber(row[i]);
        }
        out += '\n';
    }
    return out;
}

void writeCsv(const Table& t, const std::string& path) { writeFileAtomically(path, formatCsv(t)); }

// ---------------------------------------------------------------- .sto

namespace {

// Header keys as OpenSim's Storage::parseHeaders splits them: the text before
// the first space, tab or '='; the value is what follows those separators.
void splitHeaderLine(const std::string& line, std::string& key, std::string& value) {
    const auto delim = line.find_first_of(" \t=");
    key = line.substr(0, delim);
    const auto rest = delim == std::string::npos ? std::string::npos
                                                 : line.find_first_not_of(" \t=", delim);
    value = rest == std::string::npos ? std::string() : trim(line.substr(rest));
}

bool parseCount(const std::string& s, long& out) {
    const std::string v = trim(s);
    if (v.empty()) return false;
    const auto res = std::from_chars(v.data(), v.data() + v.size(), out);
    return res.ec == std::errc() && res.ptr == v.data() + v.size() && out >= 0;
}

std::string lowercase(std::string s) {
    for (auto& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return s;
}

}  // namespace

Table parseSto(const std::string& text, const std::string& file) {
    Table t;
    t.file = file;
    const auto lines = splitLines(text);
    std::size_t i = 0;
    long nRows = -1, nColumns = -1;
    int nRowsLine = 0, nColumnsLine = 0;
    bool endHeader = false;
    bool first = true;
    for (; i < lines.size(); ++i) {
        const std::string line = trim(lines[i].text);
        const int ln = lines[i].number;
        if (line.empty()) continue;
        if (line == "endheader") {
            endHeader = true;
            ++i;
            break;
        }
        const bool wasFirst = first;
        first = false;
        if (line[0] == '#') {
            t.comments.push_back(commentText(line));
            continue;
        }
        std::string key, value;
        splitHeaderLine(line, key, value);
        if (key == "nRows" || key == "nr" || key == "datarows") {
            if (!parseCount(value, nRows)) throw InputError(file, ln, key, "not a row count: '" + value + "'");
            nRowsLine = ln;
        } else if (key == "nColumns" || key == "nc" || key == "datacolumns") {
            if (!parseCount(value, nColumns))
                throw InputError(file, ln, key, "not a column count: '" + value + "'");
            nColumnsLine = ln;
        } else if (key == "inDegrees") {
            const std::string v = lowercase(value);
            if (v == "yes" || v == "y") t.in_degrees = true;
            else if (v == "no" || v == "n") t.in_degrees = false;
            else throw InputError(file, ln, key, "expected yes or no, got '" + value + "'");
        } else if (key == "version") {
            long version = 0;
            if (!parseCount(value, version)) throw InputError(file, ln, key, "not a version number: '" + value + "'");
        } else if (key == "DataType") {
            if (value != "double")
                throw InputError(file, ln, key, "only tables of double can be read, not '" + value + "'");
        } else if (key == "name") {
            t.name = value;
        } else if (wasFirst) {
            t.name = line;  // the first line of a storage file is its name
        } else {
            t.comments.push_back(line);  // description or unknown key: keep it
        }
    }
    if (!endHeader) throw InputError(file, 0, "", "no 'endheader' line: not an OpenSim storage file");

    // Column labels: the first non-blank line after endheader.
    while (i < lines.size() && isBlank(lines[i].text)) ++i;
    if (i == lines.size()) throw InputError(file, 0, "", "no column-label line after 'endheader'");
    const bool tabs = lines[i].text.find('\t') != std::string::npos;
    auto cellsOf = [tabs](const std::string& s) {
        if (!tabs) return splitOnWhitespace(s);
        auto cells = splitOn(s, '\t');
        while (!cells.empty() && trim(cells.back()).empty()) cells.pop_back();  // trailing tab
        for (auto& c : cells) c = trim(c);
        return cells;
    };
    t.header_line = lines[i].number;
    t.columns = cellsOf(lines[i].text);
    checkColumnNames(t, file, t.header_line);
    if (lowercase(t.columns.front()) != "time")
        throw InputError(file, t.header_line, t.columns.front(),
                         "the first column of a storage file must be 'time'");
    t.columns.front() = "time";  // "Time" from older tools: write it back as OpenSim does
    for (++i; i < lines.size(); ++i) {
        if (isBlank(lines[i].text)) continue;
        appendRow(t, cellsOf(lines[i].text), file, lines[i].number);
    }
    if (nColumns >= 0 && static_cast<std::size_t>(nColumns) != t.columns.size())
        throw InputError(file, nColumnsLine, "nColumns",
                         "header says " + std::to_string(nColumns) + " columns (time included), the file has " +
                             std::to_string(t.columns.size()));
    if (nRows >= 0 && static_cast<std::size_t>(nRows) != t.rows.size())
        throw InputError(file, nRowsLine, "nRows",
                         "header says " + std::to_string(nRows) + " rows, the file has " +
                             std::to_string(t.rows.size()));
    return t;
}

Table readSto(const std::string& path) { return parseSto(readWholeFile(path), path); }

std::string formatSto(const Table& t) {
    checkRectangular(t, "formatSto");
    checkComments(t, "formatSto");
    if (t.columns.empty() || t.columns.front() != "time")
        throw std::invalid_argument("formatSto: the first column must be 'time'");
    for (const auto& c : t.columns)
        if (c.empty() || c.find_first_of(" \t\r\n") != std::string::npos)
            throw std::invalid_argument("formatSto: column name '" + c +
                                        "' is empty or holds white space (OpenSim splits labels on it)");
    const std::string name = t.name.empty() ? std::string("stride") : t.name;
    // The name line must not read as a header key, a comment or a data line.
    if (name.find_first_of("=\r\n") != std::string::npos || name[0] == '#' ||
        std::isdigit(static_cast<unsigned char>(name[0])) || isBlank(name) || name == "endheader")
        throw std::invalid_argument("formatSto: unusable table name '" + name + "'");

    std::string out;
    out += name + "\n";
    out += "version=1\n";
    out += "nRows=" + std::to_string(t.rows.size()) + "\n";
    out += "nColumns=" + std::to_string(t.columns.size()) + "\n";
    out += std::string("inDegrees=") + (t.in_degrees ? "yes" : "no") + "\n";
    out += "DataType=double\n";
    for (const auto& c : t.comments) out += commentLine(c) + "\n";
    out += "endheader\n";
    for (std::size_t i = 0; i < t.columns.size(); ++i) {
        if (i) out += '\t';
        out += t.columns[i];
    }
    out += '\n';
    for (const auto& row : t.rows) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            if (i) out += '\t';
            out += formatNumber(row[i]);
        }
        out += '\n';
    }
    return out;
}

void writeSto(const Table& t, const std::string& path) { writeFileAtomically(path, formatSto(t)); }

// ---------------------------------------------------------------- by extension

namespace {
bool isStoragePath(const std::string& path) {
    return endsWithIgnoringCase(path, ".sto") || endsWithIgnoringCase(path, ".mot");
}
}  // namespace

Table readTable(const std::string& path) { return isStoragePath(path) ? readSto(path) : readCsv(path); }

void writeTable(const Table& t, const std::string& path) {
    if (isStoragePath(path)) writeSto(t, path);
    else writeCsv(t, path);
}

}  // namespace stride
