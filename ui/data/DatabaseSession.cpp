#include "ui/data/DatabaseSession.h"

#include "db/DemoDatabase.h"

#include <QDir>
#include <QFileInfo>

namespace flutter::ui {

DatabaseSession::DatabaseSession(QObject* parent) : QObject(parent) {}
DatabaseSession::~DatabaseSession() = default;

QString DatabaseSession::path() const {
    return db_ ? QString::fromStdString(db_->path()) : QString();
}

bool DatabaseSession::open(const QString& path, bool create, QString* error) {
    try {
        if (!create && !QFileInfo::exists(path))
            throw db::DbError(path.toStdString() + ": no such file");
        db::OpenOptions o;
        o.create = create;
        auto next = std::make_unique<db::Database>(path.toStdString(), o);
        db_ = std::move(next);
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
    db_.reset();
    emit changed();
}

}  // namespace flutter::ui
