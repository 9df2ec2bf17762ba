#include "ui/views/ReportExportPanel.h"

#include <QComboBox>
#include <QDesktopServices>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QUrl>

namespace flutter::ui {

ReportExportPanel::ReportExportPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("ReportExportPanel");
    auto* form = new QFormLayout(this);
    what_ = new QLabel(tr("Select a test series or a specimen in the project tree"));
    what_->setObjectName("reportSelection");
    what_->setWordWrap(true);
    form->addRow(tr("Report of"), what_);
    format_ = new QComboBox();
    format_->setObjectName("reportFormat");
    format_->addItem("PDF", "pdf");
    format_->addItem("HTML", "html");
    format_->addItem("CSV (one file per table)", "csv");
    form->addRow(tr("Format"), format_);
    auto* row = new QHBoxLayout();
    path_ = new QLineEdit();
    path_->setObjectName("reportPath");
    auto* browse = new QPushButton(tr("Browse…"));
    row->addWidget(path_, 1);
    row->addWidget(browse);
    form->addRow(tr("File"), row);
    export_ = new QPushButton(tr("Export report"));
    export_->setObjectName("exportReport");
    form->addRow(export_);
    result_ = new QLabel();
    result_->setObjectName("reportResult");
    result_->setWordWrap(true);
    result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(result_);
    open_ = new QPushButton(tr("Open report"));
    open_->setObjectName("openReport");
    open_->setEnabled(false);
    form->addRow(open_);
    connect(open_, &QPushButton::clicked, this, [this] {
        // Only from a panel on screen (headless paths never launch a viewer).
        if (isVisible() && !written_.isEmpty())
            QDesktopServices::openUrl(QUrl::fromLocalFile(written_));
    });
    connect(browse, &QPushButton::clicked, this, &ReportExportPanel::browse);
    connect(format_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            [this] { followFormat(); });
    connect(export_, &QPushButton::clicked, this, [this] {
        if (!selection_)
            return setResult(tr("Select a test series or a specimen in the project tree first"));
        if (path().isEmpty()) return setResult(tr("Choose the output file first"));
        emit exportRequested(*selection_, format(), path());
    });
    setSelection(std::nullopt);
}

void ReportExportPanel::setSelection(const std::optional<ReportSelection>& selection) {
    selection_ = selection;
    if (!selection) {
        what_->setText(tr("Select a test series or a specimen in the project tree"));
    } else {
        what_->setText((selection->scope == ReportScope::Series ? tr("series %1")
                                                                : tr("specimen %1 (all its tests)"))
                           .arg(selection->name));
        suggestPath();
    }
}

ReportFormat ReportExportPanel::format() const {
    return reportFormatFromString(format_->currentData().toString()).value_or(ReportFormat::Pdf);
}

void ReportExportPanel::setFormat(ReportFormat f) {
    format_->setCurrentIndex(format_->findData(toString(f)));
}
QString ReportExportPanel::path() const { return path_->text().trimmed(); }
void ReportExportPanel::setPath(const QString& p) { path_->setText(p); }
void ReportExportPanel::setBusy(bool busy) { export_->setEnabled(!busy); }
void ReportExportPanel::setResult(const QString& text) { result_->setText(text); }
void ReportExportPanel::setWritten(const QString& file) {
    written_ = file;
    open_->setEnabled(!file.isEmpty());
}

// PDF ↔ HTML ↔ CSV keeps the typed path: only its extension follows the format.
void ReportExportPanel::followFormat() {
    if (path().isEmpty()) return suggestPath();
    const QFileInfo f(path());
    const QString ext = f.suffix().toLower();
    const QString base = ext == "pdf" || ext == "html" || ext == "csv"
                             ? path().left(path().size() - ext.size() - 1)
                             : path();
    path_->setText(base + "." + toString(format()));
}

// The file name follows the selection and the format; the folder stays the one last used.
void ReportExportPanel::suggestPath() {
    if (!selection_) return;
    const QString dir = path().isEmpty() ? QDir::homePath() : QFileInfo(path()).absolutePath();
    QString stem = selection_->name;
    stem.replace(QRegularExpression("[^A-Za-z0-9._-]+"), "_");
    path_->setText(QDir(dir).filePath(stem + "." + toString(format())));
}

// A non-modal dialog, and only for a panel on screen: headless paths type the path instead.
void ReportExportPanel::browse() {
    if (!isVisible()) return;
    auto* dialog = new QFileDialog(this, tr("Report file"), path());
    dialog->setAcceptMode(QFileDialog::AcceptSave);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowModality(Qt::NonModal);
    connect(dialog, &QFileDialog::fileSelected, this, [this](const QString& f) { setPath(f); });
    dialog->show();
}

}  // namespace flutter::ui
