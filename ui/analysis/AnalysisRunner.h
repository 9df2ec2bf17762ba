#pragma once
// Runs analyses in the background (docs/ui/application.md, Analyses): QtConcurrent::run on the
// global pool with a ProgressCallback that reports through queued signals (the GUI thread never
// waits) and returns false once cancel() was asked, so the core throws Cancelled. One job per owner
// (a view): starting a job for an owner cancels that owner's previous job, other owners' jobs keep
// running. Results are cached by input hash in db::PredictionCache on the GUI thread (the db
// connection never leaves it): a cache hit finishes at once, without a thread.
#include "core/io/Json.h"
#include "core/numerics/SolverStatus.h"

#include <QFutureWatcher>
#include <QObject>
#include <atomic>
#include <functional>
#include <map>
#include <memory>

namespace flutter::ui {

class DatabaseSession;

// What a cache kind computes, for people ("the series' predictions" for series_prediction_v3).
QString analysisTitle(const std::string& kind);

class AnalysisRunner : public QObject {
    Q_OBJECT
public:
    using Job = std::function<Json(const ProgressCallback&)>;
    explicit AnalysisRunner(DatabaseSession& session, QObject* parent = nullptr);
    ~AnalysisRunner() override;

    // Starts `job` unless the cache holds (kind, inputs); the owner's running job is cancelled
    // first.
    void start(const QString& owner, const std::string& kind, const Json& inputs, Job job);
    void cancel();                      // every job
    void cancel(const QString& owner);  // that owner's job
    bool isRunning() const;
    bool isRunning(const QString& owner) const;
    int cacheHits() const { return hits_; }
    void waitForIdle();  // tests: blocks until every job ends (the event loop keeps turning)

signals:
    void started(const QString& owner, const QString& what);
    void progress(double fraction, const QString& message);
    void finished(const QString& owner, const flutter::Json& result, bool fromCache);
    void failed(const QString& owner, const QString& message);  // including "cancelled by the user"

private:
    struct Running {
        std::string kind;
        Json inputs;
        std::shared_ptr<std::atomic<bool>> cancel;
        QFutureWatcher<Json>* watcher = nullptr;
        std::shared_ptr<std::string> error;
    };
    void onDone(const QString& owner, QFutureWatcher<Json>* watcher);
    void abandon(Running& r);  // cancel, and let the thread end on its own

    DatabaseSession& session_;
    std::map<QString, std::unique_ptr<Running>> running_;
    int hits_ = 0;
};

}  // namespace flutter::ui
