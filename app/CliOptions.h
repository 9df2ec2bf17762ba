#pragma once
// What every subcommand shares: option parsing (--help, --json, numbers, ranges, multi-valued
// options), the JSON of common values, printing, the solver status's code and the mapping of
// errors to exit codes (docs/cli.md).
#include "core/numerics/SolverStatus.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <Eigen/Core>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace flutter {
class Json;
}

namespace flutter::app {

// Wrong arguments: exit code 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Parses args with the standard --help and --json options added; prints help and returns
// false when --help was given (caller returns 0). Throws UsageError on unknown options.
bool parseArgs(QCommandLineParser& parser, const QStringList& args, const QString& description);

// Required option value as double/int; throws UsageError naming the option.
double requireDouble(const QCommandLineParser& p, const QString& option);
double optionalDouble(const QCommandLineParser& p, const QString& option, double fallback);
int optionalInt(const QCommandLineParser& p, const QString& option, int fallback);
// An integer option that sizes work (grid points, steps, cycles): within [min, max], where max is
// the option's cap (docs/cli/aeroelastic.md, "Caps"); UsageError naming the option, the value
// and the bounds otherwise.
int optionalCount(const QCommandLineParser& p, const QString& option, int fallback, int min,
                  int max);
// The cap on the points of a range option, unless a command states a smaller one (each point
// is at least one nonlinear solve; docs/cli/aeroelastic.md, "Caps").
inline constexpr long kMaxRangePoints = 10000;
// "A:B:STEP" → values A, A+STEP, ... ≤ B (inclusive within 1e-9·STEP); a single number → {A}.
// UsageError when the range would give more than maxPoints points (counted before any is
// made, so `0:1e300:1` is refused, never an empty list) or when STEP is too small to change
// A or B (points that would all be the same number).
std::vector<double> parseRange(const QString& text, const QString& option,
                               long maxPoints = kMaxRangePoints);

// The --date of a report (YYYY-MM-DD, a day of the calendar: lab::isoTimeToSeconds' rule, e.g.
// 2026-02 has 28 days), today's UTC date when not given; UsageError naming --date otherwise.
QString reportDate(const QCommandLineParser& p);

// `--frames A B C --static D E` → `--frames A --frames B --frames C --static D --static E`,
// so that QCommandLineParser sees one value per occurrence of a multi-valued option.
QStringList expandMultiValued(const QStringList& args, const QStringList& multi);

QJsonArray toJson(const Eigen::MatrixXd& m);  // array of rows
QJsonArray toJson(const Eigen::VectorXd& v);
QJsonArray toJson(const std::vector<double>& v);
QJsonArray toJson(const std::vector<std::string>& strings);
// A core JSON value as Qt's, value by value (numbers are the same doubles).
QJsonValue toQtJson(const Json& v);

// The `reason_code` of a solver status: toString(status.code), e.g. "no_solution".
QString reasonCode(const SolverStatus& s);

// Prints compact-but-stable JSON (indented) on stdout.
void printJson(const QJsonObject& o);

// Runs body, mapping exceptions to exit codes: UsageError → 2, InputError and other
// std::exception → 1, each with its message on stderr.
int guarded(const std::function<int()>& body);

}  // namespace flutter::app
