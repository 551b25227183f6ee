// Input files are read strictly (common/config.h): a key given twice, a second
// YAML document and an oversized file are input errors naming the file and
// the line, never silently half-read.
#include <gtest/gtest.h>

#include "common/config.h"

namespace {

// The InputError of loading `text`: line and key ("" and 0 if it loaded).
std::pair<int, std::string> errorOf(const std::string& text) {
    try {
        stride::Config::loadString(text, "in.yaml");
    } catch (const stride::InputError& e) {
        EXPECT_EQ(e.file(), "in.yaml");
        return {e.line(), e.key()};
    }
    return {0, ""};
}

}  // namespace

TEST(YamlInput, ADuplicateKeyIsAnErrorAtItsSecondLine) {
    EXPECT_EQ(errorOf("mass: 2.934\nmass: -5\n"), std::make_pair(2, std::string("mass")));
    EXPECT_EQ(errorOf("body:\n  mass: 1\n  com: [0, 0]\n  mass: 2\n"), std::make_pair(4, std::string("body.mass")));
    EXPECT_EQ(errorOf("muscles:\n  - {name: a, pcsa: 1}\n  - {name: b, pcsa: 1, pcsa: 2}\n"),
              std::make_pair(3, std::string("muscles[1].pcsa")));
    EXPECT_EQ(errorOf("a: {x: 1}\nb: {x: 1}\n"), std::make_pair(0, std::string()));  // same key, other maps
}

TEST(YamlInput, ASecondDocumentIsAnError) {
    EXPECT_EQ(errorOf("---\na: 1\n").first, 0);        // one document with its marker
    EXPECT_EQ(errorOf("a: 1\n...\n# end\n").first, 0);  // and its end marker
    EXPECT_EQ(errorOf("a: 1\n---\nb: 2\n").first, 2);
    EXPECT_EQ(errorOf("---\na: 1\n---\n").first, 3);
    EXPECT_EQ(errorOf("a: 1\n...\nb: 2\n").first, 3);
    EXPECT_EQ(errorOf("a: |\n  text\n  ---\n").first, 0);  // indented: text of the scalar
}

TEST(YamlInput, InputsOverTheSizeLimitAreRefusedBeforeParsing) {
    std::string big = "a: \"";
    big += std::string(stride::Config::kMaxFileBytes, 'x');
    big += "\"\n";
    try {
        stride::Config::loadString(big, "big.yaml");
        FAIL() << "a file over the limit was parsed";
    } catch (const stride::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("16 MiB"), std::string::npos) << e.what();
    }
}

TEST(YamlInput, DefaultsAreReadWhereTheyAreWritten) {
    const stride::Config file = stride::Config::loadString(
        "defaults:\n  vmax: 12\n  tau: 3\nentries:\n  - {name: a, vmax: 10}\n", "m.yaml");
    const stride::Config entry = stride::Config::withDefaults(file["entries"].at(0), file["defaults"]);
    EXPECT_EQ(entry.number("vmax"), 10);  // the entry's own value first
    EXPECT_EQ(entry.number("tau"), 3);
    EXPECT_EQ(entry.keys(), (std::vector<std::string>{"name", "vmax", "tau"}));
    try {
        entry.positive("name");
        FAIL();
    } catch (const stride::InputError& e) {
        EXPECT_EQ(e.key(), "entries[0].name");
        EXPECT_EQ(e.line(), 5);
    }
    try {  // a default's mistake is reported at the default, not at the entry
        entry["tau"].fail("bad");
    } catch (const stride::InputError& e) {
        EXPECT_EQ(e.key(), "defaults.tau");
        EXPECT_EQ(e.line(), 3);
    }
    try {
        entry.allowOnly({"name", "vmax"});
        FAIL();
    } catch (const stride::InputError& e) {
        EXPECT_EQ(e.key(), "defaults.tau");
        EXPECT_EQ(e.line(), 3);
    }
}

// Aliases are followed with a cap: an anchor that contains itself, or nested
// aliases that expand without bound, are input errors, not a hang or a crash.
TEST(YamlInput, SelfReferenceAndAliasBombsAreInputErrors) {
    EXPECT_EQ(errorOf("a: &x [*x]\n").first, 1);
    std::string bomb = "a0: &a0 [1]\n";
    for (int i = 1; i < 8; ++i) {
        bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
        for (int k = 0; k < 10; ++k) bomb += (k ? ", *a" : "*a") + std::to_string(i - 1);
        bomb += "]\n";
    }
    EXPECT_GT(errorOf(bomb).first, 0);
    EXPECT_EQ(errorOf("a: &x {k: 1}\nb: *x\n").first, 0);  // an ordinary alias
}
