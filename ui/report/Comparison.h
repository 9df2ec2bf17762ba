#pragma once
// Predicted against measured, as report table rows. A missing prediction (the
// analysis did not converge) is written as text, never as a number.
#include <QString>
#include <QStringList>
#include <optional>

namespace flutter::ui {

inline const QString kNotConverged = QStringLiteral("n/a — not converged");
inline const QString kNotMeasured = QStringLiteral("n/a — not measured");
inline const QString kMeasuredZero = QStringLiteral("n/a — measured is zero");

// {quantity, "Predicted [unit]", "Measured [unit]", "Difference [unit]", "Difference [%]"}.
QStringList comparisonHeaders(const QString& quantity, const QString& unit);

// {label, predicted, measured, predicted - measured, 100 (predicted - measured) / |measured|}
// with `decimals` decimals ('f' format, '.' separator, locale independent; percent with one
// decimal). A prediction that is absent or not finite gives kNotConverged (or
// predictedMissing when given, e.g. "n/a — no mode shape") in its cell and in both differences;
// an absent measurement gives kNotMeasured; a zero measurement gives kMeasuredZero for percent.
QStringList comparisonRow(const QString& label, std::optional<double> predicted,
                          std::optional<double> measured, int decimals,
                          const QString& predictedMissing = kNotConverged);

// Fixed-decimals number text used by the report ("-0.00" is written "0.00").
QString formatNumber(double value, int decimals);

}  // namespace flutter::ui
