#include "ui/support/TestSupport.h"

#include <QColor>
#include <QProcess>
#include <QRegularExpression>
#include <algorithm>
#include <cstdlib>

namespace flutter::ui::test {

ToolResult runTool(const QString& program, const QStringList& args) {
    QProcess p;
    p.start(program, args);
    ToolResult r;
    if (!p.waitForFinished(30000)) {
        p.kill();
        p.waitForFinished();
        r.err = "did not finish: " + p.errorString();
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

QString pdfText(const QString& pdfPath) {
    return runTool("pdftotext", {"-layout", pdfPath, "-"}).out;
}

int pdfPageCount(const QString& pdfPath) {
    const auto r = runTool("pdfinfo", {pdfPath});
    const auto m = QRegularExpression(R"(Pages:\s+(\d+))").match(r.out);
    return r.exitCode == 0 && m.hasMatch() ? m.captured(1).toInt() : -1;
}

double greyVariance(const QImage& source) {
    const QImage image = source.convertToFormat(QImage::Format_RGB32);
    double sum = 0, sum2 = 0;
    const double n = double(image.width()) * image.height();
    for (int y = 0; y < image.height(); ++y) {
        const auto* line = reinterpret_cast<const QRgb*>(image.constScanLine(y));
        for (int x = 0; x < image.width(); ++x) {
            const double g = qGray(line[x]);
            sum += g;
            sum2 += g * g;
        }
    }
    const double mean = sum / n;
    return sum2 / n - mean * mean;
}

int pixelsNear(const QImage& source, const std::vector<QColor>& colours, int tolerance) {
    const QImage image = source.convertToFormat(QImage::Format_RGB32);
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        const auto* line = reinterpret_cast<const QRgb*>(image.constScanLine(y));
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = line[x];
            if (p == 0xffffffffu) continue;  // background
            for (const auto& c : colours) {
                const int d =
                    std::max({std::abs(qRed(p) - c.red()), std::abs(qGreen(p) - c.green()),
                              std::abs(qBlue(p) - c.blue())});
                if (d <= tolerance) {
                    ++count;
                    break;
                }
            }
        }
    }
    return count;
}

}  // namespace flutter::ui::test
