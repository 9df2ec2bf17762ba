#pragma once
#include "core/common/Error.h"

#include <string>
#include <vector>

namespace flutter::laminate {

// A ply stack: angles in degrees, bottom (z = -h/2) to top, positive rotating the fibre from
// the span axis toward the leading edge (model.md §2, the seed's Figure 1).
struct Layup {
    std::string notation;        // the text it was parsed from (empty if built by hand)
    std::vector<double> angles;  // deg, bottom -> top

    int plies() const { return static_cast<int>(angles.size()); }
    bool isSymmetric() const;  // angles read the same from both ends
};

// A malformed layup string. column() is 1-based and counts characters (a UTF-8 '±' is one).
class LayupParseError : public InputError {
public:
    LayupParseError(const std::string& text, int column, const std::string& rule)
        : InputError("layup", text, "column " + std::to_string(column) + ": " + rule),
          column_(column) {}
    int column() const { return column_; }

private:
    int column_;
};

// Parses the lab notation:
//   [0_2/90]s   [+15_2/0]s   [±45]s (also "+-45", "-+45" or "∓45")   [0/90]2s   [45/-45/0]T
// Grammar (spaces anywhere between tokens):
//   layup  := '[' group ('/' group)* ']' [count] [suffix]
//   group  := [sign] number ['_' count | subscript digits]     sign := + | - | ± | +- | ∓ | -+
//   suffix := s | S (mirror about the mid-plane) | T | t (total, as written)
//   count  := positive integer ('[0/90]2s' repeats the group list twice before mirroring)
// "±θ" expands to +θ then -θ. Angles must lie in [-90°, 90°]. Throws LayupParseError.
Layup parseLayup(const std::string& text);

}  // namespace flutter::laminate
