#pragma once
// Field-level rules shared by the records' validate() functions (GaugeRecords, TestRecords,
// RunRecords). Each throws InputError naming the field, the value and the rule.
#include <optional>
#include <string>

namespace flutter::lab {

void requireAngle(const std::string& field, double rad);  // finite, |angle| < 90 deg
void requireFiniteOpt(const std::string& field, const std::optional<double>& v);
void requirePositiveOpt(const std::string& field, const std::optional<double>& v);
void requireNonEmpty(const std::string& field, const std::string& v);
void requireTimeOrEmpty(const std::string& field, const std::string& v);  // ISO 8601 or empty

}  // namespace flutter::lab
