#include "ui/data/DatabaseSession.h"

#include "db/DemoDatabase.h"
#include "db/RunRepository.h"
#include "db/ServerTarget.h"

#include <QDir>
#include <QFileInfo>

namespace flutter::ui {

DatabaseSession::DatabaseSession(QObject* parent) : QObject(parent) {
    externalTimer_.setInterval(kExternalPollMs);
    connect(&externalTimer_, &QTimer::timeout, this, &DatabaseSession::pollExternalChanges);
}
DatabaseSession::~DatabaseSession() = default;

QString DatabaseSession::path() const {
    return db_ ? QString::fromStdString(db_->path()) : QString();
}

bool DatabaseSession::open(const QString& path, bool create, QString* error) {
    try {
        if (!create && !db::isOpenableTarget(path.toStdString()))
            throw db::DbError(path.toStdString() + ": no such file");
        db::OpenOptions o;
        o.create = create;
        auto next = std::make_unique<db::Database>(path.toStdString(), o);
        external_.reset();
        db_ = std::move(next);
        external_ = std::make_unique<db::ExternalChanges>(db_->connection());
        externalTimer_.start();
        renumbered_.clear();
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what());
        return false;
    }
    emit opened(path);
    emit changed();
    return true;
}

bool DatabaseSession::openDemo(QString* error) {
    const QString path = QString::fromStdString(db::defaultDemoDatabasePath());
    if (!QFileInfo::exists(path)) {
        try {
            QDir().mkpath(QFileInfo(path).absolutePath());
            std::vector<std::string> notes;
            db::buildDemoDatabase(path.toStdString(), db::defaultFramesDir(), &notes);
        } catch (const std::exception& e) {
            if (error) *error = QString::fromStdString(e.what());
            return false;
        }
    }
    return open(path, false, error);
}

void DatabaseSession::close() {
    externalTimer_.stop();
    external_.reset();
    db_.reset();
    emit changed();
}

void DatabaseSession::notifyChanged() {
    try {
        if (db_ && external_) external_->acknowledgeOwnWrites();
    } catch (const std::exception&) {  // the next poll may then reload once more
    }
    emit changed();
}

void DatabaseSession::beat() {
    if (!db_ || db_->readOnly()) return;
    try {
        db::RunRepository(db_->connection()).beat();
    } catch (const std::exception&) {  // busy, or not ours to write: the next beat tries again
    }
}

void DatabaseSession::pollExternalChanges() {
    if (!db_ || !external_) return;
    // The heartbeat of the runs this program has running (db/RunRepository.h), every
    // kHeartbeatIntervalSeconds of polling.
    if (++polls_ * kExternalPollMs >= 1000 * db::kHeartbeatIntervalSeconds) {
        polls_ = 0;
        beat();
    }
    try {
        if (!external_->poll()) return;
    } catch (const std::exception& e) {  // busy or gone: say so once, try again next time
        emit failed(tr("Could not look for changes by other programs: %1").arg(e.what()));
        return;
    }
    emit changedElsewhere();
    emit changed();
}

}  // namespace flutter::ui
