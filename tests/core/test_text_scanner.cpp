#include <doctest/doctest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/text_scanner.h"
#include "support/scratch_dir.h"

using namespace tdbn;
using tdbn::test::contains;
using tdbn::test::ScratchDir;
using tdbn::test::write_text;

namespace {

using Scratch = tdbn::test::RulesScratch;

}  // namespace

TEST_CASE("TextScanner strips CR and counts lines") {
    TextScanner s("a\r\nb\n\nc");
    std::string_view line;
    REQUIRE(s.next_line(line));
    CHECK(line == "a");
    REQUIRE(s.next_line(line));
    CHECK(line == "b");
    CHECK(s.line_number() == 2);
    REQUIRE(s.next_line(line));
    CHECK(line.empty());
    REQUIRE(s.next_line(line));
    CHECK(line == "c");
    CHECK(!s.next_line(line));
}

TEST_CASE("split_fields handles tabs and runs of spaces") {
    std::vector<std::string_view> f;
    split_fields("  a\t\tb  c \r", f);
    REQUIRE(f.size() == 3);
    CHECK(f[0] == "a");
    CHECK(f[2] == "c");
}

TEST_CASE("parse_finite rejects garbage, NaN and infinity") {
    CHECK(parse_finite("1.5e-3", 1, "x") == doctest::Approx(0.0015));
    CHECK(parse_finite("+2", 1, "x") == doctest::Approx(2.0));
    CHECK_THROWS_AS(parse_finite("1.5x", 3, "x"), ParseFailure);
    CHECK_THROWS_AS(parse_finite("nan", 3, "x"), ParseFailure);
    CHECK_THROWS_AS(parse_finite("inf", 3, "x"), ParseFailure);
    CHECK_THROWS_AS(parse_finite("", 3, "x"), ParseFailure);
    try {
        parse_finite("abc", 42, "length");
    } catch (const ParseFailure& f) {
        CHECK(f.line == 42);
        CHECK(f.what.find("'abc'") != std::string::npos);
    }
}

TEST_CASE("FileLines streams a file and stops at its first bad line") {
    Scratch dir;
    const std::string path = dir.path + "/t.txt";
    write_text(path, "one\r\ntwo\n\nfour\n");
    FileLines lines;
    REQUIRE(lines.open(path).ok());
    std::string_view line;
    std::vector<std::string> got;
    while (lines.next_line(line)) got.emplace_back(line);
    CHECK(got == std::vector<std::string>{"one", "two", "", "four"});
    // unread gives the last line again, with its number.
    write_text(path, "a\nb\n");
    REQUIRE(lines.open(path).ok());
    REQUIRE(lines.next_line(line));
    lines.unread();
    REQUIRE(lines.next_line(line));
    CHECK(line == "a");
    CHECK(lines.line_number() == 1);
    const auto failure = [&](const std::string& text) -> ParseFailure {
        write_text(path, text);
        REQUIRE(lines.open(path).ok());
        try {
            while (lines.next_line(line)) {
            }
        } catch (const ParseFailure& f) {
            return f;
        }
        return ParseFailure{0, ""};
    };
    std::string nul = "a\nb\n";
    nul += std::string(1, '\0') + "c\n";
    const ParseFailure binary = failure(nul);
    CHECK(binary.line == 3);
    CHECK(contains(binary.what, "NUL byte"));
    const ParseFailure cut = failure("a\nb");
    CHECK(cut.line == 2);
    CHECK(contains(cut.what, "no line end"));
    const ParseFailure long_line = failure(std::string(3 << 20, 'x'));
    CHECK(contains(long_line.what, "longer than 1 MB"));
    CHECK(!lines.open(dir.path).ok());
}

TEST_CASE("utf8_valid tells UTF-8 from stray bytes") {
    CHECK(utf8_valid("walk"));
    CHECK(utf8_valid("k\xc3\xa4nguru \xe2\x82\xac \xf0\x9f\x98\x80"));
    CHECK(!utf8_valid("w\xff.amc"));
    CHECK(!utf8_valid("\xc3"));              // cut short
    CHECK(!utf8_valid("\xc0\xaf"));          // overlong
    CHECK(!utf8_valid("\xed\xa0\x80"));      // a surrogate
    CHECK(!utf8_valid("\xf4\x90\x80\x80"));  // beyond U+10FFFF
}

TEST_CASE("file_read_all refuses a folder and a FIFO at once, naming the path") {
    ScratchDir dir("read");
    auto folder = file_read_all(dir.path);
    REQUIRE(!folder.ok());
    CHECK(folder.error().message == dir.path + ": is a folder, not a file");
    const std::string fifo = dir.path + "/pipe";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    ::alarm(10);  // opening a FIFO without O_NONBLOCK would wait for a writer forever
    auto piped = file_read_all(fifo);
    ::alarm(0);
    REQUIRE(!piped.ok());
    CHECK(piped.error().message == fifo + ": is not a regular file (a FIFO, socket or device)");
    auto device = file_read_all("/dev/zero");
    REQUIRE(!device.ok());
    CHECK(contains(device.error().message, "is not a regular file"));
    auto missing = file_read_all(dir.path + "/none.txt");
    REQUIRE(!missing.ok());
    CHECK(missing.error().message ==
          dir.path + "/none.txt: cannot open file for reading: No such file or directory");
}
