#include "app/CliOptions.h"

#include "core/common/Error.h"
#include "core/io/Json.h"
#include "core/lab/LabVocabulary.h"

#include <QDateTime>
#include <QJsonDocument>
#include <QTextStream>
#include <cmath>
#include <cstdio>

namespace flutter::app {

bool parseArgs(QCommandLineParser& parser, const QStringList& args, const QString& description) {
    parser.setApplicationDescription(description);
    parser.addHelpOption();
    parser.addOption({"json", "Print the result as JSON (stable keys, see docs/cli.md)."});
    if (!parser.parse(args)) throw UsageError(parser.errorText().toStdString());
    if (parser.isSet("help")) {
        QTextStream(stdout) << parser.helpText();
        return false;
    }
    return true;
}

static double toNumber(const QString& text, const QString& option) {
    bool ok = false;
    double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw UsageError(("--" + option + " = '" + text + "': must be a number").toStdString());
    return v;
}

double requireDouble(const QCommandLineParser& p, const QString& option) {
    if (!p.isSet(option)) throw UsageError(("--" + option + " is required").toStdString());
    return toNumber(p.value(option), option);
}

double optionalDouble(const QCommandLineParser& p, const QString& option, double fallback) {
    return p.isSet(option) ? toNumber(p.value(option), option) : fallback;
}

int optionalInt(const QCommandLineParser& p, const QString& option, int fallback) {
    if (!p.isSet(option)) return fallback;
    bool ok = false;
    int v = p.value(option).toInt(&ok);
    if (!ok)
        throw UsageError(
            ("--" + option + " = '" + p.value(option) + "': must be an integer").toStdString());
    return v;
}

int optionalCount(const QCommandLineParser& p, const QString& option, int fallback, int min,
                  int max) {
    if (!p.isSet(option)) return fallback;
    const QString text = p.value(option);
    bool ok = false;
    const int v = text.toInt(&ok);
    if (!ok || v < min || v > max)  // also "1e9" or 2^40: past the cap, never parsed as work
        throw UsageError(("--" + option + " = '" + text + "': must be an integer from " +
                          QString::number(min) + " to " + QString::number(max) + " (the cap)")
                             .toStdString());
    return v;
}

std::vector<double> parseRange(const QString& text, const QString& option, long maxPoints) {
    const QStringList parts = text.split(':');
    if (parts.size() == 1) return {toNumber(parts[0], option)};
    if (parts.size() != 3)
        throw UsageError(
            ("--" + option + " = '" + text + "': must be A or A:B:STEP").toStdString());
    double a = toNumber(parts[0], option), b = toNumber(parts[1], option),
           s = toNumber(parts[2], option);
    if (!(s > 0) || b < a)
        throw UsageError(
            ("--" + option + " = '" + text + "': needs STEP > 0 and B >= A").toStdString());
    // Counted in floating point before any point is made: (B - A)/STEP may exceed every
    // integer type (0:1e300:1), which a cast would wrap into an empty range.
    const double count = std::floor((b - a) / s + 1e-9) + 1;
    if (!(count <= static_cast<double>(maxPoints)))
        throw UsageError(("--" + option + " = '" + text + "': gives " + QString::number(count) +
                          " points, more than the cap of " + QString::number(maxPoints))
                             .toStdString());
    if (count > 1 && a + s == a)
        throw UsageError(("--" + option + " = '" + text +
                          "': STEP is too small to change A (the points would repeat)")
                             .toStdString());
    std::vector<double> v;
    const long n = static_cast<long>(count);
    for (long i = 0; i < n; ++i) v.push_back(a + i * s);
    return v;
}

QStringList expandMultiValued(const QStringList& args, const QStringList& multi) {
    QStringList out;
    QString current;
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if (i > 0 && a.startsWith("--")) {
            const QString name = a.mid(2).section('=', 0, 0);
            current = multi.contains(name) && !a.contains('=') ? name : QString();
            out << a;
            if (!current.isEmpty() && i + 1 < args.size() && !args[i + 1].startsWith("--"))
                out << args[++i];
            continue;
        }
        if (!current.isEmpty() && i > 0) {
            out << ("--" + current) << a;
            continue;
        }
        out << a;
    }
    return out;
}

QJsonArray toJson(const Eigen::MatrixXd& m) {
    QJsonArray rows;
    for (int i = 0; i < m.rows(); ++i) {
        QJsonArray r;
        for (int j = 0; j < m.cols(); ++j) r.append(m(i, j));
        rows.append(r);
    }
    return rows;
}

QJsonArray toJson(const Eigen::VectorXd& v) {
    QJsonArray a;
    for (int i = 0; i < v.size(); ++i) a.append(v(i));
    return a;
}

QJsonArray toJson(const std::vector<double>& v) {
    QJsonArray a;
    for (double x : v) a.append(x);
    return a;
}

QJsonArray toJson(const std::vector<std::string>& strings) {
    QJsonArray a;
    for (const auto& s : strings) a.append(QString::fromStdString(s));
    return a;
}

QJsonValue toQtJson(const Json& v) {
    switch (v.type()) {
    case Json::Type::Null: return QJsonValue();
    case Json::Type::Bool: return v.asBool();
    case Json::Type::Number: {
        // Whole numbers as integers, as Qt's parser reads the text the core writes for them.
        const double x = v.asNumber();
        if (x == std::floor(x) && std::fabs(x) < 1e15) return QJsonValue(qint64(x));
        return x;
    }
    case Json::Type::String: return QString::fromStdString(v.asString());
    case Json::Type::Array: {
        QJsonArray a;
        for (const auto& e : v.asArray()) a.append(toQtJson(e));
        return a;
    }
    case Json::Type::Object: {
        QJsonObject o;
        for (const auto& [k, e] : v.asObject()) o[QString::fromStdString(k)] = toQtJson(e);
        return o;
    }
    }
    return QJsonValue();
}

QString reasonCode(const SolverStatus& s) { return QString::fromStdString(toString(s.code)); }

QString reportDate(const QCommandLineParser& p) {
    if (!p.isSet("date")) return QDateTime::currentDateTimeUtc().date().toString(Qt::ISODate);
    const QString date = p.value("date");
    const std::string d = date.toStdString();
    if (d.size() != 10) throw UsageError("--date must be YYYY-MM-DD, not '" + d + "'");
    try {
        lab::isoTimeToSeconds(d, "--date");  // digits, month 1-12, a day of that month
    } catch (const InputError& e) {
        if (e.rule().rfind("must be", 0) == 0)
            throw UsageError("--date must be YYYY-MM-DD, not '" + d + "'");
        throw UsageError(e.what());
    }
    return date;
}

void printJson(const QJsonObject& o) {
    QTextStream(stdout) << QJsonDocument(o).toJson(QJsonDocument::Indented);
}

int guarded(const std::function<int()>& body) {
    try {
        return body();
    } catch (const UsageError& e) {
        std::fprintf(stderr, "flutterlab: %s\n", e.what());
        return 2;
    } catch (const InputError& e) {
        std::fprintf(stderr, "flutterlab: invalid input: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "flutterlab: %s\n", e.what());
        return 1;
    }
}

}  // namespace flutter::app
