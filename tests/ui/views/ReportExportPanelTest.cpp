// The Export report panel (docs/ui/application.md): switching PDF/HTML/CSV keeps the path the
// user typed and changes only its extension; the written report can be opened from the panel.
#include "ui/views/ReportExportPanel.h"

#include <QComboBox>
#include <QLineEdit>
#include <QPushButton>
#include <QTest>
#include <gtest/gtest.h>

using namespace flutter::ui;

TEST(ReportExportPanel, FormatSwitchKeepsTheTypedPathAndChangesOnlyItsExtension) {
    ReportExportPanel panel;
    panel.setSelection(ReportSelection{ReportScope::Series, "Series A"});
    auto* path = panel.findChild<QLineEdit*>("reportPath");
    auto* format = panel.findChild<QComboBox*>("reportFormat");
    ASSERT_TRUE(path && format);
    EXPECT_TRUE(path->text().endsWith("Series_A.pdf")) << path->text().toStdString();
    path->clear();
    QTest::keyClicks(path, "/data/tunnel day 3/flutter notes.pdf");
    format->setCurrentIndex(format->findData("html"));
    EXPECT_EQ(panel.path(), "/data/tunnel day 3/flutter notes.html");
    format->setCurrentIndex(format->findData("csv"));
    EXPECT_EQ(panel.path(), "/data/tunnel day 3/flutter notes.csv");
    format->setCurrentIndex(format->findData("pdf"));
    EXPECT_EQ(panel.path(), "/data/tunnel day 3/flutter notes.pdf");
    // A name without a report extension gets one, and keeps its own dots.
    panel.setPath("/data/run.2026-12-18");
    format->setCurrentIndex(format->findData("html"));
    EXPECT_EQ(panel.path(), "/data/run.2026-12-18.html");
}

TEST(ReportExportPanel, OpenIsOfferedForTheReportWritten) {
    ReportExportPanel panel;
    auto* open = panel.findChild<QPushButton*>("openReport");
    ASSERT_NE(open, nullptr);
    EXPECT_FALSE(open->isEnabled());  // nothing written yet
    panel.setWritten("/tmp/w0290.pdf");
    EXPECT_TRUE(open->isEnabled());
    EXPECT_EQ(panel.written(), "/tmp/w0290.pdf");
    panel.setWritten(QString());  // a failed export
    EXPECT_FALSE(open->isEnabled());
}
