// common/option_parser.h: a number is the whole text, finite and in range (a
// count a whole number), anything else an InputError naming the option; the
// synopsis lists every option, and --help stops the command.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/input_error.h"
#include "common/option_parser.h"

namespace {

struct Parsed {
    std::string input, out, name = "none";
    double accuracy = 0;
    std::int64_t repeat = 5;
    int threads = 0;
    bool quiet = false;
    std::vector<std::string> variants;
    std::vector<double> sizes;
};

stride::OptionParser parserFor(Parsed& p) {
    stride::OptionParser o("demo", "a command of the test");
    o.positional("INPUT.yaml", "the input", &p.input);
    o.text("-o", "DIR", "output", &p.out, true);
    o.alias("--output", "-o");
    o.number("--accuracy", "A", "accuracy", stride::Bound{0, 1, true, true, "Simbody asserts accuracy < 1"},
             &p.accuracy);
    o.integer("--repeat", "N", "repeats", 1, 1000, &p.repeat);
    o.integer("--threads", "N", "threads", 0, 256, &p.threads);
    o.flag("--quiet", "quiet", &p.quiet);
    o.text("--name", "NAME", "a name", &p.name);
    o.list("--variants", "A,B", "names", &p.variants);
    o.numbers("--sizes", "X,Y", "sizes", stride::Bound{-1, 1, false, false, ""}, &p.sizes);
    return o;
}

// The option the parser blamed, or "" if it accepted the arguments.
std::string blamed(const std::vector<std::string>& args) {
    Parsed p;
    try {
        parserFor(p).parse(args);
    } catch (const stride::InputError& e) {
        EXPECT_EQ(e.file(), "command line");
        return e.key();
    }
    return "";
}

}  // namespace

TEST(OptionParser, ReadsEveryKindOfOption) {
    Parsed p;
    auto o = parserFor(p);
    ASSERT_TRUE(o.parse({"in.yaml", "--output", "d", "--accuracy", "1e-3", "--repeat", "7", "--threads", "0",
                         "--quiet", "--variants", "a,,b", "--sizes", "-0.5,0.25"}));
    EXPECT_EQ(p.input, "in.yaml");
    EXPECT_EQ(p.out, "d");
    EXPECT_EQ(p.accuracy, 1e-3);
    EXPECT_EQ(p.repeat, 7);
    EXPECT_EQ(p.threads, 0);
    EXPECT_TRUE(p.quiet);
    EXPECT_EQ(p.variants, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(p.sizes, (std::vector<double>{-0.5, 0.25}));
    EXPECT_TRUE(o.given("--accuracy"));
    EXPECT_FALSE(o.given("--name"));
    EXPECT_EQ(p.name, "none");  // untouched unless given
}

TEST(OptionParser, ANumberIsWholeFiniteAndInRangeOrTheOptionIsBlamed) {
    const std::vector<std::string> base = {"in.yaml", "-o", "d"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = base;
        a.insert(a.end(), extra.begin(), extra.end());
        return blamed(a);
    };
    EXPECT_EQ(with({"--accuracy", "0.5"}), "");
    for (const char* bad : {"abc", "1x", "nan", "inf", "-inf", "1e400", "", " 0.5", "0", "1", "2", "-1e-3"})
        EXPECT_EQ(with({"--accuracy", bad}), "--accuracy") << "'" << bad << "'";
    for (const char* bad : {"abc", "1x", "1.5", "1e3", "0", "-5", "1001", "99999999999", "99999999999999999999999"})
        EXPECT_EQ(with({"--repeat", bad}), "--repeat") << "'" << bad << "'";
    EXPECT_EQ(with({"--threads", "257"}), "--threads");
    EXPECT_EQ(with({"--sizes", "0.5,x"}), "--sizes");
    EXPECT_EQ(with({"--sizes", "0.5,2"}), "--sizes");
    EXPECT_EQ(with({"--sizes", "0.5,"}), "--sizes");
    EXPECT_EQ(with({"--repeat"}), "--repeat");  // no value
    EXPECT_EQ(with({"--bogus"}), "--bogus");
    EXPECT_EQ(with({"extra.yaml"}), "extra.yaml");
    EXPECT_EQ(blamed({"in.yaml"}), "-o");         // a required option
    EXPECT_EQ(blamed({"-o", "d"}), "INPUT.yaml");  // a required argument
}

TEST(OptionParser, HelpListsEveryOptionAndStopsTheCommand) {
    Parsed p;
    auto o = parserFor(p);
    testing::internal::CaptureStdout();
    EXPECT_FALSE(o.parse({"--help"}));
    const std::string help = testing::internal::GetCapturedStdout();
    EXPECT_EQ(help.rfind("usage: " + o.synopsis() + "\n", 0), 0u) << help;
    for (const auto& name : o.optionNames()) {
        EXPECT_NE(help.find("  " + name), std::string::npos) << name;
        EXPECT_NE(o.synopsis().find(name), std::string::npos) << name;
    }
    EXPECT_EQ(o.synopsis(),
              "stride demo INPUT.yaml -o DIR [--accuracy A] [--repeat N] [--threads N] [--quiet] [--name NAME] "
              "[--variants A,B] [--sizes X,Y]");
    EXPECT_NE(help.find("(0, 1)"), std::string::npos) << "the bounds are shown";
}

TEST(Bound, OpenAndClosedEnds) {
    const stride::Bound b{0, 1, true, false, "why"};
    EXPECT_FALSE(b.contains(0));
    EXPECT_TRUE(b.contains(1));
    EXPECT_FALSE(b.contains(std::nan("")));
    EXPECT_EQ(b.text(), "(0, 1]");
    EXPECT_EQ(b.violation("2"), "must lie in (0, 1] (why), found 2");
}
