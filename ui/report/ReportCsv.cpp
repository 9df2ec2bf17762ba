#include "ui/report/ReportCsv.h"

#include "core/io/Csv.h"
#include "ui/common/AtomicFile.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

namespace flutter::ui {
namespace {

std::string row(const QStringList& fields) {
    std::vector<std::string> f;
    f.reserve(static_cast<std::size_t>(fields.size()));
    for (const auto& s : fields) f.push_back(s.toStdString());
    return csv::joinRow(f) + "\r\n";
}

}  // namespace

QByteArray tableToCsv(const ReportTable& table) {
    std::string out = row(table.headers);
    for (const auto& r : table.rows) out += row(r);
    return QByteArray::fromStdString(out);
}

QString csvPathForTable(const QString& base, int index, const ReportTable& table) {
    QString slug = table.caption.toLower();
    slug.replace(QRegularExpression("[^a-z0-9]+"), "-");
    slug.remove(QRegularExpression("^-+|-+$"));
    if (slug.isEmpty()) slug = "table";
    const QFileInfo info(base);
    const QString stem =
        info.suffix().toLower() == "csv" ? info.completeBaseName() : info.fileName();
    return info.dir().filePath(
        QString("%1-%2-%3.csv").arg(stem).arg(index, 2, 10, QChar('0')).arg(slug.left(48)));
}

QStringList writeReportCsv(const ReportDocument& doc, const QString& base, QString* error) {
    const auto tables = doc.tables();
    if (tables.empty()) {
        if (error) *error = QString("%1: the report has no table to write as CSV").arg(base);
        return {};
    }
    QStringList written;
    int index = 0;
    for (const auto* t : tables) {
        const QString path = csvPathForTable(base, ++index, *t);
        if (!writeFileAtomically(path, tableToCsv(*t), error)) return {};
        written << path;
    }
    return written;
}

}  // namespace flutter::ui
