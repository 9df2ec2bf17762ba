#include "ui/analysis/ReportExportJob.h"

#include "db/Database.h"
#include "ui/analysis/QueuedProgress.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QThread>
#include <QtConcurrent/QtConcurrentRun>

namespace flutter::ui {

ReportExportJob::ReportExportJob(QObject* parent) : QObject(parent) {}

ReportExportJob::~ReportExportJob() {
    if (watcher_) {
        cancel_->store(true);
        watcher_->disconnect(this);
        watcher_->waitForFinished();
        delete watcher_;
    }
}

bool ReportExportJob::start(const QString& databasePath, const ReportSelection& selection,
                            ReportFormat format, const QString& path, const ReportContext& context,
                            QString* error) {
    if (watcher_) {
        if (error) *error = tr("a report is already being written");
        return false;
    }
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    watcher_ = new QFutureWatcher<Outcome>(this);
    connect(watcher_, &QFutureWatcher<Outcome>::finished, this, &ReportExportJob::onDone);
    auto cancelFlag = cancel_;
    const ProgressCallback cb = queuedProgress(this, cancelFlag);
    emit started(tr("%1 report of %2").arg(toString(format).toUpper(), selection.name));
    const std::string dbPath = databasePath.toStdString();
    watcher_->setFuture(QtConcurrent::run([dbPath, selection, format, path, context,
                                           cb]() -> Outcome {
        Outcome o;
        try {
            db::OpenOptions opts;  // a report only reads: never created, migrated or written
            opts.readOnly = true;
            db::Database database(dbPath, opts);
            o.ok = writeReport(database, selection, format, path, context, cb, &o.files, &o.error);
        } catch (const std::exception& e) {
            o.ok = false;
            o.error = QString::fromStdString(e.what());
        }
        return o;
    }));
    return true;
}

void ReportExportJob::cancel() {
    if (cancel_) cancel_->store(true);
}

void ReportExportJob::onDone() {
    if (!watcher_) return;
    const Outcome o = watcher_->result();
    watcher_->deleteLater();
    watcher_ = nullptr;
    emit finished(o.ok, o.files, o.error);
}

void ReportExportJob::waitForIdle() {
    while (watcher_) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(2);
    }
}

}  // namespace flutter::ui
