#include "ui/analysis/AnalysisRunner.h"

#include "db/PredictionCache.h"
#include "ui/analysis/QueuedProgress.h"
#include "ui/data/DatabaseSession.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QThread>
#include <QtConcurrent/QtConcurrentRun>

namespace flutter::ui {

QString analysisTitle(const std::string& kind) {
    // The cache kind without its version, in the words of the status bar ("Computing …").
    const std::string base = kind.substr(0, kind.rfind("_v"));
    if (base == "series_prediction") return QObject::tr("the series' predictions");
    if (base == "static_prediction") return QObject::tr("the static-test prediction");
    if (base == "vibration_prediction") return QObject::tr("the vibration-test prediction");
    if (base == "frame_prediction") return QObject::tr("the airfoil-frame prediction");
    QString words = QString::fromStdString(base);
    return words.replace('_', ' ');
}

AnalysisRunner::AnalysisRunner(DatabaseSession& session, QObject* parent)
    : QObject(parent), session_(session) {
    qRegisterMetaType<flutter::Json>("flutter::Json");
}

AnalysisRunner::~AnalysisRunner() {
    for (auto& [owner, r] : running_) {
        r->cancel->store(true);
        r->watcher->disconnect(this);
        r->watcher->waitForFinished();
        delete r->watcher;
    }
}

bool AnalysisRunner::isRunning() const { return !running_.empty(); }
bool AnalysisRunner::isRunning(const QString& owner) const { return running_.count(owner) > 0; }

void AnalysisRunner::abandon(Running& r) {
    r.cancel->store(true);
    r.watcher->disconnect(this);
    auto* w = r.watcher;  // let it finish on its own; delete when done
    connect(w, &QFutureWatcher<Json>::finished, w, &QObject::deleteLater);
    if (w->isFinished()) w->deleteLater();
}

void AnalysisRunner::start(const QString& owner, const std::string& kind, const Json& inputs,
                           Job job) {
    if (auto it = running_.find(owner); it != running_.end()) {
        abandon(*it->second);
        running_.erase(it);
    }
    if (session_.isOpen()) {
        try {
            if (auto hit =
                    db::PredictionCache(session_.database().connection()).get(kind, inputs)) {
                ++hits_;
                emit finished(owner, *hit, true);
                return;
            }
        } catch (const std::exception&) {  // an unreadable cache entry: recompute
        }
    }
    auto r = std::make_unique<Running>();
    r->kind = kind;
    r->inputs = inputs;
    r->cancel = std::make_shared<std::atomic<bool>>(false);
    r->error = std::make_shared<std::string>();
    r->watcher = new QFutureWatcher<Json>(this);
    auto* watcher = r->watcher;
    connect(watcher, &QFutureWatcher<Json>::finished, this,
            [this, owner, watcher] { onDone(owner, watcher); });
    auto cancelFlag = r->cancel;
    auto error = r->error;
    running_[owner] = std::move(r);
    const ProgressCallback cb = queuedProgress(this, cancelFlag);
    emit started(owner, analysisTitle(kind));
    watcher->setFuture(QtConcurrent::run([job, cb, error]() -> Json {
        try {
            return job(cb);
        } catch (const std::exception& e) {
            *error = e.what();
            return Json();
        }
    }));
}

void AnalysisRunner::cancel() {
    for (auto& [owner, r] : running_) r->cancel->store(true);
}

void AnalysisRunner::cancel(const QString& owner) {
    if (auto it = running_.find(owner); it != running_.end()) it->second->cancel->store(true);
}

void AnalysisRunner::onDone(const QString& owner, QFutureWatcher<Json>* watcher) {
    auto it = running_.find(owner);
    if (it == running_.end() || it->second->watcher != watcher) return;
    std::unique_ptr<Running> r = std::move(it->second);
    running_.erase(it);
    const Json result = r->watcher->result();
    r->watcher->deleteLater();
    if (!r->error->empty() || result.isNull()) {
        emit failed(owner, r->error->empty() ? tr("no result") : QString::fromStdString(*r->error));
        return;
    }
    if (session_.isOpen()) {
        try {
            db::PredictionCache(session_.database().connection()).put(r->kind, r->inputs, result);
        } catch (const std::exception&) {  // a read-only database: keep going without the cache
        }
    }
    emit finished(owner, result, false);
}

void AnalysisRunner::waitForIdle() {
    while (!running_.empty()) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(2);
    }
}

}  // namespace flutter::ui
