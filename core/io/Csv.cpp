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

Reader::Reader(std::istream& in) : in_(&in) {
    fill();
    if (end_ - p_ >= 3 && std::string_view(p_, 3) == "\xEF\xBB\xBF") p_ += 3;  // UTF-8 BOM
}

Reader::Reader(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") p_ += 3;
}

bool Reader::fill() {
    if (!in_ || !*in_) return false;
    constexpr size_t kBlock = 64 * 1024;
    block_.resize(kBlock);
    in_->read(block_.data(), static_cast<std::streamsize>(kBlock));
    block_.resize(static_cast<size_t>(in_->gcount()));
    p_ = block_.data();
    end_ = p_ + block_.size();
    return !block_.empty();
}

int Reader::peek() {
    if (p_ == end_ && !fill()) return -1;
    return static_cast<unsigned char>(*p_);
}

int Reader::get() {
    const int c = peek();
    if (c >= 0) ++p_;
    return c;
}

bool Reader::next(std::vector<std::string>& rec) {
    rec.clear();
    // Comment and blank lines at record start.
    for (;;) {
        const int c = peek();
        if (c < 0) return false;
        if (c == '#') {
            get();
            std::string comment;
            for (int d = get(); d >= 0 && d != '\n'; d = get()) comment += static_cast<char>(d);
            if (!comment.empty() && comment.back() == '\r') comment.pop_back();
            comments_.push_back(std::move(comment));
            ++lineNo_;
        } else if (c == '\n') {
            get();
            ++lineNo_;
        } else if (c == '\r') {
            get();
            if (peek() != '\n') {  // a lone CR ends a record of one empty field
                recordLine_ = lineNo_++;
                rec.emplace_back();
                return true;
            }
            get();
            ++lineNo_;
        } else {
            break;
        }
    }
    recordLine_ = lineNo_;
    std::string field;
    bool quoted = false, wasQuoted = false;
    for (;;) {
        const int ch = get();
        if (ch < 0) {
            if (quoted)
                throw InputError("CSV line " + std::to_string(recordLine_), "",
                                 "unterminated quoted field");
            rec.push_back(std::move(field));
            return true;
        }
        if (quoted) {
            if (ch == '"' && peek() == '"') {
                get();
                field += '"';
            } else if (ch == '"') {
                quoted = false;
            } else {
                if (ch == '\n') ++lineNo_;
                field += static_cast<char>(ch);
            }
        } else if (ch == '"' && field.empty() && !wasQuoted) {
            quoted = wasQuoted = true;
        } else if (ch == ',') {
            rec.push_back(std::move(field));
            field.clear();
            wasQuoted = false;
        } else if (ch == '\n' || ch == '\r') {
            if (ch == '\r' && peek() == '\n') get();
            rec.push_back(std::move(field));
            ++lineNo_;
            return true;
        } else {
            field += static_cast<char>(ch);
        }
    }
}

Table parse(const std::string& text, bool hasHeader) {
    Table t;
    Reader r{std::string_view(text)};
    std::vector<std::string> rec;
    bool headerDone = !hasHeader;
    while (r.next(rec)) {
        if (!headerDone) {
            t.header = rec;
            headerDone = true;
        } else {
            t.rows.push_back(rec);
            t.rowLines.push_back(r.line());
        }
    }
    t.comments = r.comments();
    return t;
}

void throwNoDataRows(const std::string& source, bool headerSeen) {
    throw InputError(source, headerSeen ? "header only" : "empty file",
                     "holds no data rows: a file needs its header row and at least one data row "
                     "(nothing was imported)");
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
