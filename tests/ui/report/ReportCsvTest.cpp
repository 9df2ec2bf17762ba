#include "ui/report/ReportCsv.h"
#include "core/io/Csv.h"
#include "ui/support/SampleReport.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace flutter::ui;

TEST(ReportCsv, EveryTableRoundTripsThroughTheCsvParser) {
    const auto doc = test::sampleReport();
    for (const auto* t : doc.tables()) {
        const QByteArray bytes = tableToCsv(*t);
        EXPECT_TRUE(bytes.endsWith("\r\n"));
        const auto parsed = flutter::csv::parse(bytes.toStdString());
        ASSERT_EQ(parsed.header.size(), static_cast<std::size_t>(t->headers.size()));
        ASSERT_EQ(parsed.rows.size(), t->rows.size());
        for (std::size_t r = 0; r < t->rows.size(); ++r)
            for (int c = 0; c < t->rows[r].size(); ++c)
                EXPECT_EQ(QString::fromStdString(parsed.rows[r][static_cast<std::size_t>(c)]),
                          t->rows[r][c]);
    }
}

TEST(ReportCsv, QuotesUserStrings) {
    ReportTable t;
    t.headers = QStringList{"Specimen", "Value"};
    t.rows.push_back(QStringList{test::kNastySpecimen, "1.0"});
    EXPECT_EQ(tableToCsv(t),
              QByteArray("Specimen,Value\r\n\"<b>\"\"O'Brien\"\" & co<b>\",1.0\r\n"));
}

TEST(ReportCsv, WritesOneFilePerTableByteIdentically) {
    QTemporaryDir dir;
    const QString base = dir.filePath("report.csv");
    QString error;
    const QStringList first = writeReportCsv(test::sampleReport(), base, &error);
    ASSERT_EQ(first.size(), 2) << error.toStdString();
    EXPECT_EQ(QFileInfo(first[0]).fileName(), "report-01-natural-frequencies.csv");
    EXPECT_EQ(QFileInfo(first[1]).fileName(), "report-02-flutter-speed-per-root-angle.csv");
    auto bytes = [](const QString& p) {
        QFile f(p);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    };
    const QByteArray a = bytes(first[0]);
    ASSERT_TRUE(writeReportCsv(test::sampleReport(), base, &error).size() == 2);
    EXPECT_EQ(bytes(first[0]), a);
    EXPECT_TRUE(a.contains("2nd bending,n/a — not converged,63.00"));
}

TEST(ReportCsv, EmptyTableHasItsHeaderAndNoTableIsAnError) {
    const auto doc = test::emptySeriesReport();
    ASSERT_EQ(doc.tables().size(), 1u);
    EXPECT_EQ(tableToCsv(*doc.tables()[0]),
              QByteArray(
                  "Root angle,Predicted [m/s],Measured [m/s],Difference [m/s],Difference [%]\r\n"));
    QString error;
    EXPECT_TRUE(writeReportCsv(ReportDocument{}, "/tmp/x.csv", &error).isEmpty());
    EXPECT_TRUE(error.contains("no table"));
}
