#pragma once
// The open database of the desktop application: one db::Database on the GUI
// thread (db connections are thread-affine; background analyses get plain inputs, never the
// connection). Emits changed() after every write so views reload their data.
#include "db/Database.h"
#include "db/ExternalChanges.h"

#include <QObject>
#include <QString>
#include <QTimer>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>

namespace flutter::ui {

class DatabaseSession : public QObject {
    Q_OBJECT
public:
    explicit DatabaseSession(QObject* parent = nullptr);
    ~DatabaseSession() override;

    // Opens (create=false) or creates (create=true) path; on failure keeps the current one.
    bool open(const QString& path, bool create, QString* error = nullptr);
    // The demo database at db::defaultDemoDatabasePath() (FLUTTERLAB_DEMO_DB), built with
    // db::buildDemoDatabase (frames from db::defaultFramesDir()) when missing.
    bool openDemo(QString* error = nullptr);
    void close();

    bool isOpen() const { return static_cast<bool>(db_); }
    db::Database& database() { return *db_; }
    QString path() const;

    // After every write of ours: views reload (and our writes are not taken for another
    // program's on a server database).
    void notifyChanged();
    // Looks whether another program or station changed the records (db::ExternalChanges):
    // then emits changedElsewhere() and changed(). A timer calls it every
    // kExternalPollMs while a database is open.
    void pollExternalChanges();
    static constexpr int kExternalPollMs = 1000;
    // The heartbeat of the runs this program has running (the poll beats every
    // db::kHeartbeatIntervalSeconds): another station recovers them only once it stops.
    void beat();
    void notifyFailed(const QString& message) { emit failed(message); }

    // Ids of entities an undo removed and a redo inserted again under another id: commands
    // made before keep the old id and look the current one up here (per table, transitively).
    void renumber(const std::string& table, std::int64_t from, std::int64_t to) {
        renumbered_.erase({table, to});  // `to` is a live id again
        renumbered_[{table, from}] = to;
    }
    std::int64_t currentId(const std::string& table, std::int64_t id) const {
        std::size_t steps = 0;  // bounded: a chain is never longer than the map
        for (auto it = renumbered_.find({table, id});
             it != renumbered_.end() && steps++ <= renumbered_.size();
             it = renumbered_.find({table, id}))
            id = it->second;
        return id;
    }

signals:
    void changed();
    void opened(const QString& path);
    void failed(const QString& message);  // a write that did not happen (e.g. an undo db/ refused)
    void changedElsewhere();              // another program changed the records

private:
    std::unique_ptr<db::Database> db_;
    std::unique_ptr<db::ExternalChanges> external_;
    QTimer externalTimer_;
    int polls_ = 0;  // polls since the last heartbeat
    std::map<std::pair<std::string, std::int64_t>, std::int64_t> renumbered_;
};

}  // namespace flutter::ui
