#pragma once
#include <istream>
#include <string>
#include <vector>

namespace flutter::csv {

// RFC 4180 CSV: fields separated by commas, optionally quoted with ", doubled quotes inside
// quotes, newlines allowed inside quoted fields. Lines starting with '#' outside a record are
// comments and are returned separately. CRLF is accepted.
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
