#pragma once
// Line-oriented scanning of text files for the motion parsers.
// Handles LF and CRLF, tabs and runs of spaces; reports failures with a 1-based line number.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"

namespace tdbn {

// Thrown inside a parser for bad input; parsers catch it and return Error "path:line: what".
struct ParseFailure {
    std::size_t line;
    std::string what;
};

// Reads a whole file into memory. Refuses anything but a regular file (a folder, FIFO or device,
// without blocking on it) and files larger than `max_bytes`.
Result<std::string> file_read_all(const std::string& path, std::size_t max_bytes = std::size_t(1)
                                                                                   << 31);

// Walks a text buffer line by line. Lines exclude the terminator (and a trailing '\r').
class TextScanner {
  public:
    explicit TextScanner(std::string_view text) : text_(text) {}

    // Next line, or false at end of buffer. Empty and comment lines are returned too.
    bool next_line(std::string_view& line);
    // Number of the line last returned by next_line (1-based); 0 before the first.
    std::size_t line_number() const { return line_; }
    // Puts the last line back so the next call returns it again.
    void unread() {
        pos_ = last_start_;
        --line_;
    }
    bool at_end() const { return pos_ >= text_.size(); }
    // Offset of the next unread byte.
    std::size_t position() const { return pos_; }

  private:
    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t last_start_ = 0;
    std::size_t line_ = 0;
};

// The lines of a regular file, read in blocks: a large file is never held whole, and a parser
// that fails stops the reading at its first error. The interface of TextScanner; a NUL byte, a
// line longer than 1 MB and a last line without a line end are each a ParseFailure at its line.
// Not copyable.
class FileLines {
  public:
    FileLines() = default;
    FileLines(const FileLines&) = delete;
    FileLines& operator=(const FileLines&) = delete;
    ~FileLines();

    // Opens `path`: a regular file only (a folder, FIFO or device is refused without blocking).
    Status open(const std::string& path);
    // The file's size in bytes when it was opened.
    std::uint64_t size() const { return size_; }
    // Next line (valid until the next call), or false at the end of the file.
    bool next_line(std::string_view& line);
    std::size_t line_number() const { return line_; }
    // Puts the last line back so the next call returns it again.
    void unread() {
        unread_ = true;
        --line_;
    }

  private:
    bool fill();

    int fd_ = -1;
    std::uint64_t size_ = 0;
    std::string buffer_, last_;
    std::size_t pos_ = 0, line_ = 0;
    bool eof_ = false, unread_ = false;
};

// Splits `line` at spaces and tabs into `out` (cleared first); no allocation when `out` has room.
void split_fields(std::string_view line, std::vector<std::string_view>& out);

// Strips leading and trailing spaces, tabs and '\r'.
std::string_view trim(std::string_view s);

// Parses a finite double from the whole token; throws ParseFailure naming the token otherwise.
double parse_finite(std::string_view token, std::size_t line, std::string_view what);

// Parses a non-negative integer from the whole token, at most `max`; throws ParseFailure.
long parse_count(std::string_view token, std::size_t line, std::string_view what, long max);

// Up to six significant digits, for messages: "10000", "1e+12", "0.01" (never 300 digits).
std::string short_number(double v);

// Appends the shortest decimal text that reads back to exactly `v`.
void append_shortest(std::string& out, double v);

// An Error "source:line: binary data" when `text` holds a NUL byte (it is no text file).
std::optional<Error> text_reject_binary(std::string_view text, const std::string& source);

// An Error "source:line: the last line has no line end" when `text` ends inside a line: a file
// cut short (by a full disk or an interrupted copy) would otherwise read as a shorter whole.
std::optional<Error> text_reject_unterminated(std::string_view text, const std::string& source);

// True when `text` is well-formed UTF-8 (no stray, overlong or surrogate sequences).
bool utf8_valid(std::string_view text);

// Quotes a token for an error message, shortened and with control bytes escaped.
std::string quote_token(std::string_view token);

}  // namespace tdbn
