#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/text_scanner.h"

using namespace tdbn;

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

TEST_CASE("file_write_atomic replaces whole files and refuses to overwrite without permission") {
    const std::string dir =
        std::filesystem::temp_directory_path() / ("tdbn_atomic_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/out.txt";
    REQUIRE(file_write_atomic(path, "first").ok());
    CHECK(!file_write_atomic(path, "second", /*overwrite=*/false).ok());
    CHECK(file_read_all(path).value() == "first");
    REQUIRE(file_write_atomic(path, "second").ok());
    CHECK(file_read_all(path).value() == "second");
    // A folder that does not exist: an error, and nothing is left behind.
    CHECK(!file_write_atomic(dir + "/missing/out.txt", "x").ok());
    std::size_t n = 0;
    for ([[maybe_unused]] auto& e : std::filesystem::directory_iterator(dir)) ++n;
    CHECK(n == 1);
    std::filesystem::remove_all(dir);
}
