#include "core/io/Csv.h"

#include "core/io/NumberText.h"

#include "core/common/Error.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace flutter::csv {

int Table::column(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return static_cast<int>(i);
    return -1;
}

Table parse(const std::string& text, bool hasHeader) {
    Table t;
    size_t i = 0;
    const size_t n = text.size();
    int line = 1;
    bool headerDone = !hasHeader;
    while (i < n) {
        // Comment or blank line at record start.
        if (text[i] == '#') {
            size_t e = text.find('\n', i);
            std::string c = text.substr(i + 1, (e == std::string::npos ? n : e) - i - 1);
            if (!c.empty() && c.back() == '\r') c.pop_back();
            t.comments.push_back(c);
            i = (e == std::string::npos) ? n : e + 1;
            ++line;
            continue;
        }
        if (text[i] == '\n' || (text[i] == '\r' && i + 1 < n && text[i + 1] == '\n')) {
            i += (text[i] == '\r') ? 2 : 1;
            ++line;
            continue;
        }
        const int startLine = line;
        std::vector<std::string> rec;
        std::string field;
        bool quoted = false, wasQuoted = false;
        for (;;) {
            if (i >= n) {
                if (quoted)
                    throw InputError("CSV line " + std::to_string(startLine), "",
                                     "unterminated quoted field");
                rec.push_back(field);
                break;
            }
            char ch = text[i];
            if (quoted) {
                if (ch == '"') {
                    if (i + 1 < n && text[i + 1] == '"') {
                        field += '"';
                        i += 2;
                    } else {
                        quoted = false;
                        ++i;
                    }
                } else {
                    if (ch == '\n') ++line;
                    field += ch;
                    ++i;
                }
                continue;
            }
            if (ch == '"' && field.empty() && !wasQuoted) {
                quoted = wasQuoted = true;
                ++i;
            } else if (ch == ',') {
                rec.push_back(field);
                field.clear();
                wasQuoted = false;
                ++i;
            } else if (ch == '\n' || ch == '\r') {
                rec.push_back(field);
                i += (ch == '\r' && i + 1 < n && text[i + 1] == '\n') ? 2 : 1;
                ++line;
                break;
            } else {
                field += ch;
                ++i;
            }
        }
        if (!headerDone) {
            t.header = std::move(rec);
            headerDone = true;
        } else {
            t.rows.push_back(std::move(rec));
            t.rowLines.push_back(startLine);
        }
    }
    return t;
}

std::string escape(const std::string& f) {
    bool need = f.find_first_of(",\"\r\n") != std::string::npos ||
                (!f.empty() && (f.front() == ' ' || f.back() == ' '));
    if (!need) return f;
    std::string out = "\"";
    for (char c : f) {
        if (c == '"') out += '"';
        out += c;
    }
    out += '"';
    return out;
}

std::string joinRow(const std::vector<std::string>& fields) {
    std::string out;
    for (size_t i = 0; i < fields.size(); ++i) {
        if (i) out += ',';
        out += escape(fields[i]);
    }
    return out;
}

double toDouble(const std::string& text, const std::string& field) {
    size_t b = text.find_first_not_of(" \t");
    size_t e = text.find_last_not_of(" \t\r");
    if (b == std::string::npos) throw InputError(field, text, "must be a number");
    std::string s = text.substr(b, e - b + 1);
    // A leading '+' is how the lab writes a positive angle; NumberText takes the rest.
    if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.erase(0, 1);
    std::string why;
    const auto v = numtext::parseDouble(s, &why);
    if (!v) {
        if (why.find("finite") != std::string::npos)
            throw InputError(field, text, "must be a finite number");
        throw InputError(field, text,
                         "must be a number (decimal, '.' as the decimal point: no hex, no "
                         "decimal comma, no thousands separator)");
    }
    return *v;
}

std::string trim(const std::string& s) {
    const size_t b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    const size_t e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

namespace {

// Reads the quoted field whose opening quote is at line[i]; returns its text and leaves i just
// past the closing quote.
std::string quotedField(const std::string& line, size_t& i, const std::string& where) {
    std::string field;
    for (++i;; ++i) {
        if (i >= line.size()) throw InputError(where, line, "has an unterminated quoted field");
        if (line[i] != '"') {
            field += line[i];
        } else if (i + 1 < line.size() && line[i + 1] == '"') {
            field += '"';
            ++i;
        } else {
            ++i;
            return field;
        }
    }
}

}  // namespace

std::vector<std::string> splitLine(const std::string& line, const std::string& where) {
    std::vector<std::string> out;
    size_t i = 0;
    for (;;) {
        const size_t b = line.find_first_not_of(" \t\r", i);
        if (b != std::string::npos && line[b] == '"') {
            i = b;
            out.push_back(quotedField(line, i, where));
            const size_t next = line.find_first_not_of(" \t\r", i);
            if (next == std::string::npos) break;
            if (line[next] != ',')
                throw InputError(where, line,
                                 "has text after the closing quote of field " +
                                     std::to_string(out.size()) + " (quote the whole field)");
            i = next + 1;
            continue;
        }
        const size_t e = line.find(',', i);
        out.push_back(trim(line.substr(i, e == std::string::npos ? std::string::npos : e - i)));
        if (e == std::string::npos) break;
        i = e + 1;
    }
    return out;
}

}  // namespace flutter::csv
