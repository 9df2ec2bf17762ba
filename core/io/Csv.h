#pragma once
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace flutter::csv {

// RFC 4180 CSV: fields separated by commas, optionally quoted with ", doubled quotes inside
// quotes, newlines allowed inside quoted fields. Lines starting with '#' outside a record are
// comments and are returned separately. CRLF and LF line ends are accepted, and so is a UTF-8
// byte-order mark at the start of the text (spreadsheet programs write one).
struct Table {
    std::vector<std::string> comments;  // comment lines without the leading '#', in order
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::vector<int> rowLines;  // 1-based line number where each row starts

    // Column index by header name, or -1.
    int column(const std::string& name) const;
};

// Parses text; throws InputError naming the line on unterminated quotes.
Table parse(const std::string& text, bool hasHeader = true);

// Reads the records of a CSV text one at a time, by the rules of parse(), from a stream (read in
// 64 KiB blocks) or from text in memory (not copied): an importer validates and stores each row
// as it comes and never holds the whole file. Blank lines are skipped; '#' lines outside a record
// are comments, collected in comments().
class Reader {
public:
    explicit Reader(std::istream& in);
    explicit Reader(std::string_view text);  // `text` must outlive the reader
    Reader(const Reader&) = delete;
    Reader& operator=(const Reader&) = delete;

    // The next record into `fields`; false at the end of the text. Throws InputError naming the
    // line on an unterminated quoted field.
    bool next(std::vector<std::string>& fields);
    int line() const { return recordLine_; }  // 1-based line where the last record starts
    const std::vector<std::string>& comments() const { return comments_; }

private:
    int peek();  // the next byte (0..255), or -1 at the end
    int get();
    bool fill();
    std::istream* in_ = nullptr;
    std::string block_;
    const char* p_ = nullptr;
    const char* end_ = nullptr;
    int lineNo_ = 1, recordLine_ = 0;
    std::vector<std::string> comments_;
};

// The one answer of every importer to a file that holds no data row (docs/database.md, "CSV
// files"): an empty file (nothing but blank and comment lines) and a header-only file are both
// refused, naming the source; nothing is written. `headerSeen` tells which of the two it is.
[[noreturn]] void throwNoDataRows(const std::string& source, bool headerSeen);

// Quotes a field when it holds a comma, quote, CR or LF (or leading/trailing space).
std::string escape(const std::string& field);
std::string joinRow(const std::vector<std::string>& fields);

// Parses a double strictly: the whole string (surrounding blanks aside) must be one finite
// number; throws InputError naming `field` otherwise.
double toDouble(const std::string& text, const std::string& field);

// The text without leading and trailing blanks (space, tab, CR); "" when it is all blanks.
std::string trim(const std::string& s);

// Splits one line (no line break in it) into its fields for line-oriented readers (time-history
// files, airfoil frames). Quote-aware: a field whose first non-blank character is " is quoted,
// its text runs to the closing quote, a doubled quote inside stands for one quote, and commas
// inside are part of the field; the quoted text is kept exactly. Unquoted fields are trimmed.
// Blanks around a quoted field are dropped. An empty line is one empty field. Throws InputError
// naming `where` on an unterminated quote or on text after a closing quote.
std::vector<std::string> splitLine(const std::string& line, const std::string& where = "CSV line");

}  // namespace flutter::csv
