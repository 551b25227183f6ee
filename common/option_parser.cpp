#include "common/option_parser.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>

#include "common/input_error.h"

namespace stride {

namespace {

const char* const kWhere = "command line";

std::vector<std::string> splitCommas(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
    if (!text.empty() && text.back() == ',') out.push_back("");
    return out;
}

}  // namespace

OptionParser::OptionParser(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)) {}

OptionParser::Option* OptionParser::find(const std::string& name) {
    for (auto& o : options_) {
        if (o.name == name) return &o;
        for (const auto& a : o.aliases)
            if (a == name) return &o;
    }
    return nullptr;
}

OptionParser::Option& OptionParser::add(const std::string& name, const std::string& value, const std::string& help) {
    options_.push_back(Option{name, {}, value, help, false, false, {}});
    return options_.back();
}

OptionParser& OptionParser::rest(const std::string& name, const std::string& help,
                                 std::vector<std::string>* target, bool required) {
    rest_ = {name, help, target, required};
    return *this;
}

OptionParser& OptionParser::positional(const std::string& name, const std::string& help, std::string* target,
                                       bool required) {
    positionals_.push_back({name, help, target, required});
    return *this;
}

OptionParser& OptionParser::flag(const std::string& name, const std::string& help, bool* target) {
    add(name, "", help).set = [target](const std::string&, const std::string&) { *target = true; };
    return *this;
}

OptionParser& OptionParser::text(const std::string& name, const std::string& value, const std::string& help,
                                 std::string* target, bool required) {
    Option& o = add(name, value, help);
    o.required = required;
    o.set = [target](const std::string& option, const std::string& v) {
        if (v.empty()) throw InputError(kWhere, 0, option, "expected a value, found an empty text");
        *target = v;
    };
    return *this;
}

OptionParser& OptionParser::list(const std::string& name, const std::string& value, const std::string& help,
                                 std::vector<std::string>* target) {
    add(name, value, help).set = [target](const std::string&, const std::string& v) {
        target->clear();
        for (const auto& item : splitCommas(v))
            if (!item.empty()) target->push_back(item);
    };
    return *this;
}

OptionParser& OptionParser::numbers(const std::string& name, const std::string& value, const std::string& help,
                                    const Bound& bound, std::vector<double>* target) {
    add(name, value, help).set = [target, bound](const std::string& option, const std::string& v) {
        target->clear();
        for (const auto& item : splitCommas(v)) {
            double x = 0;
            if (!parseFiniteNumber(item, x))
                throw InputError(kWhere, 0, option, "expected a list of finite numbers, found '" + v + "'");
            if (!bound.contains(x)) throw InputError(kWhere, 0, option, bound.violation(item));
            target->push_back(x);
        }
        if (target->empty()) throw InputError(kWhere, 0, option, "expected at least one number");
    };
    return *this;
}

OptionParser& OptionParser::number(const std::string& name, const std::string& value, const std::string& help,
                                   const Bound& bound, double* target) {
    add(name, value, help + " " + bound.text()).set = [target, bound](const std::string& option,
                                                                      const std::string& v) {
        double x = 0;
        if (!parseFiniteNumber(v, x)) throw InputError(kWhere, 0, option, "expected a finite number, found '" + v + "'");
        if (!bound.contains(x)) throw InputError(kWhere, 0, option, bound.violation(v));
        *target = x;
    };
    return *this;
}

OptionParser& OptionParser::integer(const std::string& name, const std::string& value, const std::string& help,
                                    std::int64_t lo, std::int64_t hi, std::int64_t* target) {
    add(name, value, help + " [" + std::to_string(lo) + ", " + std::to_string(hi) + "]").set =
        [target, lo, hi](const std::string& option, const std::string& v) {
            char* end = nullptr;
            errno = 0;
            const long long x = std::strtoll(v.c_str(), &end, 10);
            const bool whole = !v.empty() && !std::isspace(static_cast<unsigned char>(v[0])) &&
                               end == v.c_str() + v.size() && errno != ERANGE;
            if (!whole) throw InputError(kWhere, 0, option, "expected a whole number, found '" + v + "'");
            if (x < lo || x > hi)
                throw InputError(kWhere, 0, option,
                                 "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " + v);
            *target = x;
        };
    return *this;
}

OptionParser& OptionParser::integer(const std::string& name, const std::string& value, const std::string& help,
                                    std::int64_t lo, std::int64_t hi, int* target) {
    auto wide = std::make_shared<std::int64_t>(0);
    integer(name, value, help, lo, hi, wide.get());
    auto inner = options_.back().set;
    options_.back().set = [inner, wide, target](const std::string& option, const std::string& v) {
        inner(option, v);
        *target = static_cast<int>(*wide);
    };
    return *this;
}

OptionParser& OptionParser::alias(const std::string& alias, const std::string& name) {
    Option* o = find(name);
    if (!o) throw std::logic_error("OptionParser::alias: no option " + name);
    o->aliases.push_back(alias);
    return *this;
}

OptionParser& OptionParser::note(const std::string& text) {
    notes_.push_back(text);
    return *this;
}

bool OptionParser::parse(const std::vector<std::string>& args) {
    std::size_t nextPositional = 0;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            std::cout << help();
            return false;
        }
        if (a.size() > 1 && a[0] == '-' && !(std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.')) {
            Option* o = find(a);
            if (!o) throw InputError(kWhere, 0, a, "unknown option (stride " + command_ + " --help lists them)");
            if (o->value.empty()) {
                o->set(a, "");
            } else {
                if (i + 1 >= args.size()) throw InputError(kWhere, 0, a, "option needs a value (" + o->value + ")");
                o->set(a, args[++i]);
            }
            o->given = true;
            continue;
        }
        if (nextPositional < positionals_.size()) {
            *positionals_[nextPositional++].target = a;
        } else if (rest_.target) {
            rest_.target->push_back(a);
        } else {
            throw InputError(kWhere, 0, a, "unexpected argument");
        }
    }
    if (rest_.target && rest_.required && rest_.target->empty())
        throw InputError(kWhere, 0, rest_.name, "missing argument (usage: " + synopsis() + ")");
    for (std::size_t k = nextPositional; k < positionals_.size(); ++k)
        if (positionals_[k].required)
            throw InputError(kWhere, 0, positionals_[k].name, "missing argument (usage: " + synopsis() + ")");
    for (const auto& o : options_)
        if (o.required && !o.given)
            throw InputError(kWhere, 0, o.name, "missing option (usage: " + synopsis() + ")");
    return true;
}

bool OptionParser::given(const std::string& name) const {
    for (const auto& o : options_)
        if (o.name == name) return o.given;
    return false;
}

std::string OptionParser::synopsis() const {
    std::string s = "stride " + command_;
    for (const auto& p : positionals_) s += p.required ? " " + p.name : " [" + p.name + "]";
    if (rest_.target) s += rest_.required ? " " + rest_.name + "..." : " [" + rest_.name + "...]";
    for (const auto& o : options_) {
        if (!o.required) continue;
        s += " " + o.name + (o.value.empty() ? "" : " " + o.value);
    }
    for (const auto& o : options_) {
        if (o.required) continue;
        s += " [" + o.name + (o.value.empty() ? "" : " " + o.value) + "]";
    }
    return s;
}

std::string OptionParser::help() const {
    std::ostringstream h;
    h << "usage: " << synopsis() << "\n\n" << summary_ << "\n";
    if (!positionals_.empty() || !options_.empty()) h << "\n";
    auto line = [&](const std::string& left, const std::string& text) {
        h << "  " << left;
        if (left.size() < 26) h << std::string(26 - left.size(), ' ');
        else h << "\n" << std::string(28, ' ');
        h << text << "\n";
    };
    for (const auto& p : positionals_) line(p.name, p.help);
    if (rest_.target) line(rest_.name + "...", rest_.help);
    for (const auto& o : options_) {
        std::string left = o.name;
        for (const auto& a : o.aliases) left += ", " + a;
        if (!o.value.empty()) left += " " + o.value;
        line(left, o.help);
    }
    line("-h, --help", "this text");
    for (const auto& n : notes_) h << "\n" << n << "\n";
    return h.str();
}

std::vector<std::string> OptionParser::optionNames() const {
    std::vector<std::string> out;
    for (const auto& o : options_) out.push_back(o.name);
    return out;
}

}  // namespace stride
