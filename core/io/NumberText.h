#pragma once
// Numbers as text, independent of the process locale (Qt's QCoreApplication calls
// setlocale(LC_ALL, ""), after which printf/strtod write and read "0,28" under de_DE). Every
// number the program writes to or reads from a file goes through here: std::to_chars and
// std::from_chars, which never consult the locale.
//
// Writing, one rule per kind of value (docs/database.md, "Numbers in files"):
//  - values stored as they are (SI CSV columns, JSON, time-history samples): significant(v, 17),
//    as printf("%.17g") in the C locale wrote them before (exact round trip; the bytes of stored
//    JSON and of the goldens do not change);
//  - values converted to the lab's units on the way out (mm, g, deg, °C): 15 significant
//    digits, so that the conversion's last-bit noise does not show (0.28 m/s, not
//    0.28000000000000003);
//  - shortest(v), the fewest digits that read back to the same double (0.1 is "0.1"), for
//    text that is compared, not stored (messages, the record fingerprints of db/RepoSupport).
// Reading: decimal text only, '.' as the decimal point, an optional exponent; no hex, no
// inf/nan, no thousands separators, no surrounding blanks (callers trim first).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace flutter::numtext {

std::string shortest(double v);                 // round-trip exact
std::string significant(double v, int digits);  // as printf("%.*g") in the C locale
std::string fixed(double v, int decimals);      // as printf("%.*f") in the C locale
std::string integer(std::int64_t v);

// The whole text as a finite decimal number, or nullopt (and why, when `why` is given).
std::optional<double> parseDouble(std::string_view text, std::string* why = nullptr);
// The whole text as a decimal integer in range, or nullopt: "6.7", "1e10", "0x5F0" and
// "99999999999999999999" are refused (why says which rule).
std::optional<std::int64_t> parseInteger(std::string_view text, std::string* why = nullptr);

}  // namespace flutter::numtext
