#include "core/lab/FieldRules.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/lab/LabVocabulary.h"

#include <cmath>

namespace flutter::lab {

namespace {
constexpr double kRightAngle = units::kPi / 2;
}  // namespace

void requireAngle(const std::string& field, double rad) {
    requireFinite(field, rad);
    if (!(std::fabs(rad) < kRightAngle))
        throw InputError(field, InputError::str(units::radToDeg(rad)) + " deg",
                         "|angle| must be below 90 deg");
}
void requireFiniteOpt(const std::string& field, const std::optional<double>& v) {
    if (v) requireFinite(field, *v);
}
void requirePositiveOpt(const std::string& field, const std::optional<double>& v) {
    if (v) requirePositive(field, *v);
}
void requireNonEmpty(const std::string& field, const std::string& v) {
    if (v.empty()) throw InputError(field, "", "must not be empty");
}
void requireTimeOrEmpty(const std::string& field, const std::string& v) {
    if (!v.empty()) isoTimeToSeconds(v, field);
}

}  // namespace flutter::lab
