#include "core/text_scanner.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace tdbn {

Result<std::string> file_read_all(const std::string& path, std::size_t max_bytes) {
    // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below like any
    // other file that is not a regular one.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return Error{path + ": cannot open file for reading: " + std::strerror(errno)};
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0)
        return Error{path + ": cannot read the file's status: " + std::strerror(errno)};
    if (S_ISDIR(st.st_mode)) return Error{path + ": is a folder, not a file"};
    if (!S_ISREG(st.st_mode))
        return Error{path + ": is not a regular file (a FIFO, socket or device)"};
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (size > max_bytes)
        return Error{path + ": file is " + std::to_string(size) +
                     " bytes, more than the limit of " + std::to_string(max_bytes)};
    std::string data(static_cast<std::size_t>(size), '\0');
    std::size_t done = 0;
    while (done < data.size()) {
        const ssize_t n = ::read(fd, data.data() + done, data.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return Error{path + ": read failed: " + std::strerror(errno)};
        if (n == 0) break;  // the file shrank while being read
        done += static_cast<std::size_t>(n);
    }
    data.resize(done);
    return data;
}

FileLines::~FileLines() {
    if (fd_ >= 0) ::close(fd_);
}

Status FileLines::open(const std::string& path) {
    if (fd_ >= 0) ::close(fd_);
    buffer_.clear();
    last_.clear();
    pos_ = line_ = 0;
    eof_ = unread_ = false;
    fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) return Error{path + ": cannot open file for reading: " + std::strerror(errno)};
    struct stat st {};
    if (::fstat(fd_, &st) != 0)
        return Error{path + ": cannot read the file's status: " + std::strerror(errno)};
    if (S_ISDIR(st.st_mode)) return Error{path + ": is a folder, not a file"};
    if (!S_ISREG(st.st_mode))
        return Error{path + ": is not a regular file (a FIFO, socket or device)"};
    size_ = static_cast<std::uint64_t>(st.st_size);
    return Ok{};
}

bool FileLines::fill() {
    constexpr std::size_t kBlock = 1 << 16, kMaxLine = 1 << 20;
    if (eof_ || fd_ < 0) return false;
    buffer_.erase(0, pos_);
    pos_ = 0;
    if (buffer_.size() > kMaxLine)
        throw ParseFailure{line_ + 1,
                           buffer_.find('\0') != std::string::npos
                               ? "binary data (NUL byte) in a text file"
                               : "a line longer than 1 MB (this is no motion text file)"};
    const std::size_t old = buffer_.size();
    buffer_.resize(old + kBlock);
    ssize_t n = 0;
    do n = ::read(fd_, buffer_.data() + old, kBlock);
    while (n < 0 && errno == EINTR);
    if (n < 0) throw ParseFailure{line_ + 1, std::string("read failed: ") + std::strerror(errno)};
    buffer_.resize(old + static_cast<std::size_t>(n));
    if (n == 0) eof_ = true;
    return n > 0;
}

bool FileLines::next_line(std::string_view& line) {
    if (unread_) {
        unread_ = false;
        ++line_;
        line = last_;
        return true;
    }
    std::size_t end = 0;
    for (;;) {
        end = buffer_.find('\n', pos_);
        if (end != std::string::npos) break;
        if (!fill()) {
            if (pos_ >= buffer_.size()) return false;
            if (!trim(std::string_view(buffer_).substr(pos_)).empty())
                throw ParseFailure{line_ + 1,
                                   "the last line has no line end (is the file cut short?)"};
            end = buffer_.size();
            break;
        }
    }
    std::size_t stop = end;
    if (stop > pos_ && buffer_[stop - 1] == '\r') --stop;
    last_.assign(buffer_, pos_, stop - pos_);
    pos_ = end + 1;
    ++line_;
    if (last_.find('\0') != std::string::npos)
        throw ParseFailure{line_, "binary data (NUL byte) in a text file"};
    line = last_;
    return true;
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

std::string short_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

void append_shortest(std::string& out, double v) {
    char buf[32];
    const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, ptr);
}

std::optional<Error> text_reject_binary(std::string_view text, const std::string& source) {
    const std::size_t at = text.find('\0');
    if (at == std::string_view::npos) return std::nullopt;
    const auto line =
        1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    return Error{source + ":" + std::to_string(line) + ": binary data (NUL byte) in a text file"};
}

std::optional<Error> text_reject_unterminated(std::string_view text, const std::string& source) {
    const std::size_t last_end = text.rfind('\n');
    const std::string_view tail =
        last_end == std::string_view::npos ? text : text.substr(last_end + 1);
    if (trim(tail).empty()) return std::nullopt;
    const auto line = 1 + std::count(text.begin(), text.end(), '\n');
    return Error{source + ":" + std::to_string(line) +
                 ": the last line has no line end (is the file cut short?)"};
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
        throw ParseFailure{
            line, "expected a number for " + std::string(what) + ", found " + quote_token(token)};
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

bool utf8_valid(std::string_view text) {
    const auto* p = reinterpret_cast<const unsigned char*>(text.data());
    const std::size_t n = text.size();
    for (std::size_t i = 0; i < n;) {
        const unsigned c = p[i];
        std::size_t len = 0;
        unsigned min = 0, code = 0;
        if (c < 0x80) {
            ++i;
            continue;
        } else if ((c & 0xE0) == 0xC0) {
            len = 2, min = 0x80, code = c & 0x1F;
        } else if ((c & 0xF0) == 0xE0) {
            len = 3, min = 0x800, code = c & 0x0F;
        } else if ((c & 0xF8) == 0xF0) {
            len = 4, min = 0x10000, code = c & 0x07;
        } else {
            return false;
        }
        if (i + len > n) return false;
        for (std::size_t k = 1; k < len; ++k) {
            if ((p[i + k] & 0xC0) != 0x80) return false;
            code = (code << 6) | (p[i + k] & 0x3F);
        }
        if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
        i += len;
    }
    return true;
}

}  // namespace tdbn
