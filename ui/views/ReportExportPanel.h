#pragma once
// The Export ▸ Report panel (docs/ui/application.md, Export ▸ Report), a dock of the main window
// and never a modal dialog: what is selected in the project tree (a series, or a specimen: all its
// tests), the format (PDF, HTML, CSV) and the output path (typed, or chosen with a non-modal
// QFileDialog that opens only when the panel is on screen), and Export. The window runs the export
// in the background (ReportExportJob) and shows progress, Cancel and the result in the status bar.
#include "ui/report/ReportComposer.h"

#include <QWidget>
#include <optional>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace flutter::ui {

class ReportExportPanel : public QWidget {
    Q_OBJECT
public:
    explicit ReportExportPanel(QWidget* parent = nullptr);

    void setSelection(const std::optional<ReportSelection>& selection);
    const std::optional<ReportSelection>& selection() const { return selection_; }
    ReportFormat format() const;
    void setFormat(ReportFormat format);
    QString path() const;
    void setPath(const QString& path);
    void setBusy(bool busy);  // Export disabled while a report is being written
    void setResult(const QString& text);
    // The report last written (the Open button opens it); empty: none.
    void setWritten(const QString& file);
    const QString& written() const { return written_; }

signals:
    void exportRequested(const flutter::ui::ReportSelection& selection,
                         flutter::ui::ReportFormat format, const QString& path);

private:
    void browse();
    void suggestPath();
    void followFormat();
    QString written_;
    QPushButton* open_ = nullptr;
    std::optional<ReportSelection> selection_;
    QLabel* what_ = nullptr;
    QComboBox* format_ = nullptr;
    QLineEdit* path_ = nullptr;
    QPushButton* export_ = nullptr;
    QLabel* result_ = nullptr;
};

}  // namespace flutter::ui
