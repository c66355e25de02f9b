#include "core/text_scanner.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <system_error>

namespace tdbn {

Result<std::string> file_read_all(const std::string& path, std::size_t max_bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{path + ": cannot open file for reading"};
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) return Error{path + ": cannot determine file size"};
    if (static_cast<std::size_t>(size) > max_bytes)
        return Error{path + ": file is " + std::to_string(size) + " bytes, more than the limit of " +
                     std::to_string(max_bytes)};
    in.seekg(0, std::ios::beg);
    std::string data(static_cast<std::size_t>(size), '\0');
    if (size > 0 && !in.read(data.data(), size)) return Error{path + ": read failed"};
    return data;
}

bool TextScanner::next_line(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    last_start_ = pos_;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::size_t stop = end;
    if (stop > pos_ && text_[stop - 1] == '\r') --stop;
    line = text_.substr(pos_, stop - pos_);
    pos_ = end + 1;
    ++line_;
    return true;
}

void split_fields(std::string_view line, std::vector<std::string_view>& out) {
    out.clear();
    std::size_t i = 0;
    const std::size_t n = line.size();
    while (i < n) {
        while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        if (i >= n) break;
        std::size_t j = i;
        while (j < n && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
        out.push_back(line.substr(i, j - i));
        i = j;
    }
}

std::string_view trim(std::string_view s) {
    std::size_t a = 0, b = s.size();
    while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r')) ++a;
    while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
    return s.substr(a, b - a);
}

void append_shortest(std::string& out, double v) {
    char buf[32];
    const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, ptr);
}

std::optional<Error> text_reject_binary(std::string_view text, const std::string& source) {
    const std::size_t at = text.find('\0');
    if (at == std::string_view::npos) return std::nullopt;
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    return Error{source + ":" + std::to_string(line) + ": binary data (NUL byte) in a text file"};
}

std::string quote_token(std::string_view token) {
    std::string out = "'";
    const std::size_t limit = 40;
    for (std::size_t i = 0; i < token.size() && i < limit; ++i) {
        const unsigned char c = static_cast<unsigned char>(token[i]);
        if (c < 0x20 || c >= 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        } else {
            out += static_cast<char>(c);
        }
    }
    if (token.size() > limit) out += "...";
    out += "'";
    return out;
}

double parse_finite(std::string_view token, std::size_t line, std::string_view what) {
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (first != last && *first == '+') ++first;
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || ptr != last || token.empty())
        throw ParseFailure{line, "expected a number for " + std::string(what) + ", found " +
                                     quote_token(token)};
    if (!std::isfinite(value))
        throw ParseFailure{line, std::string(what) + " is not finite: " + quote_token(token)};
    return value;
}

long parse_count(std::string_view token, std::size_t line, std::string_view what, long max) {
    long value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size() || token.empty())
        throw ParseFailure{line, "expected a whole number for " + std::string(what) + ", found " +
                                     quote_token(token)};
    if (value < 0 || value > max)
        throw ParseFailure{line, std::string(what) + " " + std::to_string(value) +
                                     " is outside 0.." + std::to_string(max)};
    return value;
}

}  // namespace tdbn
