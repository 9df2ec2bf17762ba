#pragma once
// Helpers for the UI tests: run poppler tools, measure images.
#include <QColor>
#include <QImage>
#include <QString>
#include <QStringList>
#include <vector>

namespace flutter::ui::test {

struct ToolResult {
    int exitCode = -1;
    QString out;
    QString err;
};

// Runs program with args (30 s limit) and collects its output.
ToolResult runTool(const QString& program, const QStringList& args);

// Text of a PDF by `pdftotext -layout FILE -`.
QString pdfText(const QString& pdfPath);

// Pages reported by `pdfinfo`; -1 when unreadable.
int pdfPageCount(const QString& pdfPath);

// Variance of the grey level over all pixels (0 for a blank image).
double greyVariance(const QImage& image);

// Pixels within tolerance (largest channel difference) of one of colours: how much of a plot
// is drawn in its series' colours (not background, axes, grid or badges).
int pixelsNear(const QImage& image, const std::vector<QColor>& colours, int tolerance = 40);

}  // namespace flutter::ui::test
