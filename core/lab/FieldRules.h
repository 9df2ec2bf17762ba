#pragma once
// Field-level rules shared by the records' validate() functions (GaugeRecords, TestRecords,
// RunRecords, structure::Specimen, laminate materials). Each throws InputError naming the
// field, the value and the rule.
#include <cstddef>
#include <optional>
#include <string>

namespace flutter::lab {

void requireAngle(const std::string& field, double rad);  // finite, |angle| < 90 deg
void requireFiniteOpt(const std::string& field, const std::optional<double>& v);
void requirePositiveOpt(const std::string& field, const std::optional<double>& v);
void requireNonEmpty(const std::string& field, const std::string& v);
void requireTimeOrEmpty(const std::string& field, const std::string& v);  // ISO 8601 or empty

// Text of the notebook (docs/database.md, "Validation"). Lengths count characters (Unicode
// code points), not bytes.
inline constexpr std::size_t kMaxNameChars = 64;      // codes, names, labels, short words
inline constexpr std::size_t kMaxNotesChars = 10000;  // notes, reasons, sources
// A name: valid UTF-8, 1 to 64 characters (0 to 64 when !required), no control characters
// (U+0000-U+001F, U+007F-U+009F) and no leading or trailing space.
void requireName(const std::string& field, const std::string& v, bool required = true);
// A specimen code: a required name without the path separators '/' and '\' (it names files).
void requireCode(const std::string& field, const std::string& v);
// Free text: valid UTF-8, no NUL, at most 10,000 characters (line breaks and tabs allowed).
void requireNotes(const std::string& field, const std::string& v);
// `v` as it can be shown in a message: invalid UTF-8 bytes and control characters as \xNN,
// cut after 80 characters.
std::string shownText(const std::string& v);

}  // namespace flutter::lab
