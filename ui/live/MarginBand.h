#pragma once
// The flutter margin of a tunnel speed U to a predicted onset U_onset (docs/acquisition.md,
// "Damping estimate and flutter margin"): m = (U_onset − U)/U_onset, in three bands:
// m ≥ 20 % normal, 10 % ≤ m < 20 % caution, m < 10 % warning (also beyond the onset, m < 0).
#include <QString>

namespace flutter::ui {

enum class MarginBand { Normal, Caution, Warning };
constexpr double kCautionMargin = 0.20, kWarningMargin = 0.10;

// (U_onset − U)/U_onset; InputError unless the onset is positive and the speed not negative.
double marginToOnset(double onsetVelocity, double speed);
MarginBand marginBand(double margin);
QString toText(MarginBand b);  // "normal", "CAUTION", "WARNING"

}  // namespace flutter::ui
