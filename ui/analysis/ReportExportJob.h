#pragma once
// File ▸ Export ▸ Report in the background: ui::writeReport runs on a
// QtConcurrent worker that opens its OWN db::Database on the file (connections are per thread),
// read-only (db::OpenOptions::readOnly: a report only reads; no creation, no migration, no
// recovery of running runs, nothing written: a read-only file or folder gives its report),
// with a ProgressCallback that reports through queued signals and returns false once cancel()
// was asked (writeReport then writes nothing and fails with the reason). One export at a time.
#include "ui/report/ReportComposer.h"

#include <QFutureWatcher>
#include <QObject>
#include <QStringList>
#include <atomic>
#include <memory>

namespace flutter::ui {

class ReportExportJob : public QObject {
    Q_OBJECT
public:
    explicit ReportExportJob(QObject* parent = nullptr);
    ~ReportExportJob() override;

    // False (and error) when an export is already running; otherwise started.
    bool start(const QString& databasePath, const ReportSelection& selection, ReportFormat format,
               const QString& path, const ReportContext& context, QString* error = nullptr);
    void cancel();
    bool isRunning() const { return watcher_ != nullptr; }
    void waitForIdle();  // tests: blocks until the export ends (the event loop keeps turning)

signals:
    void started(const QString& what);
    void progress(double fraction, const QString& message);
    void finished(bool ok, const QStringList& files, const QString& error);

private:
    struct Outcome {
        bool ok = false;
        QStringList files;
        QString error;
    };
    void onDone();
    QFutureWatcher<Outcome>* watcher_ = nullptr;
    std::shared_ptr<std::atomic<bool>> cancel_;
};

}  // namespace flutter::ui
