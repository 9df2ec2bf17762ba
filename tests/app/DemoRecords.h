#pragma once
// Helpers of the report CLI tests: a specimen's records as `flutterlab db export` writes them,
// a CSV report written by `flutterlab report` read back as tables, and checks of the
// comparison columns (docs/ui/plots-and-reports.md: predicted − measured and
// 100 (p − m)/|m| of the printed cells, within their rounding).
#include "CliRunner.h"

#include "core/io/Csv.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <gtest/gtest.h>
#include <string>
#include <utility>
#include <vector>

namespace demotest {

struct CsvTable {
    std::string file;  // "r-03-natural-frequencies-....csv"
    std::vector<std::string> headers;
    std::vector<std::vector<std::string>> rows;
    bool isComparison() const {
        return headers.size() >= 5 && headers[1].rfind("Predicted", 0) == 0 &&
               headers[2].rfind("Measured", 0) == 0 && headers[4] == "Difference [%]";
    }
};

struct Report {
    std::string error;
    std::vector<CsvTable> tables;
    std::string goldenText;  // "# file\r\n" + the file's bytes, for every file in order
    // The first table whose file name's caption slug starts with slug.
    const CsvTable* find(const std::string& slug) const {
        for (const auto& t : tables) {
            const auto dash = t.file.find('-', t.file.find('-') + 1);  // after "r-NN-"
            if (dash != std::string::npos && t.file.compare(dash + 1, slug.size(), slug) == 0)
                return &t;
        }
        return nullptr;
    }
};

inline bool isNumber(const std::string& s) {
    try {
        flutter::csv::toDouble(s, "cell");
        return true;
    } catch (...) {
        return false;
    }
}
inline double number(const std::string& s) {
    EXPECT_TRUE(isNumber(s)) << "not a number: " << s;
    return isNumber(s) ? flutter::csv::toDouble(s, "cell") : NAN;
}
// Half a unit in the last printed place of s.
inline double halfUlp(const std::string& s) {
    const auto dot = s.find('.');
    const int decimals = dot == std::string::npos ? 0 : static_cast<int>(s.size() - dot - 1);
    return 0.5 * std::pow(10.0, -decimals);
}

// Checks every row of a comparison table: numbers → the differences recomputed from the
// printed predicted and measured cells; a missing prediction → text (never a number) in the
// prediction and both difference cells. Returns the number of rows checked numerically.
inline int expectConsistentDifferences(const CsvTable& t) {
    int n = 0;
    for (const auto& row : t.rows) {
        if (!isNumber(row[1])) {
            EXPECT_EQ(row[1].rfind("n/a", 0), 0u) << t.file << ": " << row[1];
            EXPECT_EQ(row[3], row[1]) << t.file;
            EXPECT_EQ(row[4], row[1]) << t.file;
            continue;
        }
        if (!isNumber(row[2])) {
            EXPECT_EQ(row[2].rfind("n/a", 0), 0u) << t.file << ": " << row[2];
            EXPECT_FALSE(isNumber(row[3]) || isNumber(row[4])) << t.file;
            continue;
        }
        const double p = number(row[1]), m = number(row[2]);
        const double e = halfUlp(row[1]) + halfUlp(row[2]);  // rounding of the two printed cells
        EXPECT_NEAR(number(row[3]), p - m, e + halfUlp(row[3]) + 1e-9) << t.file << ": " << row[0];
        if (m != 0) {
            // |d(100 (p − m)/|m|)| ≤ 100 (e/|m| + |p − m| e/m²), plus the cell's own rounding.
            const double ePct =
                100 * (e / std::abs(m) + std::abs(p - m) * e / (m * m)) + halfUlp(row[4]) + 1e-9;
            EXPECT_NEAR(number(row[4]), 100 * (p - m) / std::abs(m), ePct)
                << t.file << ": " << row[0];
        }
        ++n;
    }
    return n;
}

// `flutterlab db export --specimen CODE` of a database: the specimen's JSON document.
inline QJsonObject exportSpecimen(const std::string& db, const std::string& code,
                                  const QString& dir) {
    const QString out = dir + "/export-" + QString::fromStdString(code);
    const auto r = clitest::runCli(
        {"db", "export", "--db", db, "--specimen", code, "--out", out.toStdString()});
    EXPECT_EQ(r.code, 0) << r.err;
    const std::string text =
        clitest::slurp((out + "/specimen_" + QString::fromStdString(code) + ".json").toStdString());
    return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
}

// `flutterlab report --format csv` of one selection into dir (created), read back.
inline Report writeCsvReport(const std::string& db, const std::string& scopeOption,
                             const std::string& name, const QString& dir,
                             const std::string& env = "") {
    Report rep;
    QDir().mkpath(dir);
    const auto r =
        clitest::runCli({"report", "--db", db, scopeOption, name, "--format", "csv", "--out",
                         (dir + "/r.csv").toStdString(), "--date", "2024-06-01", "--json"},
                        env);
    if (r.code != 0) {
        rep.error = r.err;
        return rep;
    }
    const auto files =
        QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object()["files"].toArray();
    for (const auto& f : files) {
        const std::string path = f.toString().toStdString();
        const std::string bytes = clitest::slurp(path);
        CsvTable t;
        t.file = QFileInfo(f.toString()).fileName().toStdString();
        const auto parsed = flutter::csv::parse(bytes);
        t.headers = parsed.header;
        t.rows = parsed.rows;
        rep.tables.push_back(std::move(t));
        rep.goldenText += "# " + rep.tables.back().file + "\r\n" + bytes;
    }
    return rep;
}

// A static point's load [N]: load_N, else g · weights_kg; NaN when neither.
inline double pointLoadN(const QJsonObject& p) {
    if (p["load_N"].isDouble()) return p["load_N"].toDouble();
    if (p["weights_kg"].isDouble()) return 9.80665 * p["weights_kg"].toDouble();
    return NAN;
}

// The (tip load [N], tip deflection [m]) points of an exported force test with both given.
inline std::vector<std::pair<double, double>> staticPoints(const QJsonObject& test) {
    std::vector<std::pair<double, double>> v;
    for (const auto& x : test["points"].toArray()) {
        const auto p = x.toObject();
        const double load = pointLoadN(p);
        if (std::isfinite(load) && p["deflection_m"].isDouble())
            v.emplace_back(load, p["deflection_m"].toDouble());
    }
    return v;
}

// The (tip moment [N·m], twist [rad]) points of a couple test: ±F at the edges, M = F c.
inline std::vector<std::pair<double, double>> couplePoints(const QJsonObject& test, double chord) {
    std::vector<std::pair<double, double>> v;
    for (const auto& x : test["points"].toArray()) {
        const auto p = x.toObject();
        const double load = pointLoadN(p);
        if (std::isfinite(load) && p["twist_rad"].isDouble())
            v.emplace_back(load * chord, p["twist_rad"].toDouble());
    }
    return v;
}

// Least-squares slope dy/dx with intercept (throughOrigin = false) of points.
inline double lsSlope(const std::vector<std::pair<double, double>>& pts, bool throughOrigin) {
    double sx = 0, sy = 0;
    for (const auto& [x, y] : pts) sx += x, sy += y;
    const double n = static_cast<double>(pts.size());
    const double mx = throughOrigin ? 0 : sx / n, my = throughOrigin ? 0 : sy / n;
    double sxy = 0, sxx = 0;
    for (const auto& [x, y] : pts) sxy += (x - mx) * (y - my), sxx += (x - mx) * (x - mx);
    return sxy / sxx;
}

}  // namespace demotest
