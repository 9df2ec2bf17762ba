#include "app/SpecimenLookup.h"

#include "core/common/Error.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/MaterialRepository.h"
#include "db/SpecimenRepository.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <map>

namespace flutter::app {

namespace {

// The shared reference folder beside the checkout: <repo>/../shared/data/mcalister, found from
// the executable in <repo>/build*/bin/.
std::string framesDirBesideSourceTree() {
    const std::string env = db::defaultFramesDir();
    if (!env.empty()) return env;
    const QString dir = QCoreApplication::applicationDirPath() + "/../../../shared/data/mcalister";
    return QFileInfo(dir).isDir() ? QDir(dir).absolutePath().toStdString() : std::string();
}

struct OpenedLibrary {
    laminate::MaterialLibrary materials;
};

// Material libraries per database path, kept for the process' lifetime (CLI commands are
// short-lived; SpecimenSource::materials points into this cache).
std::map<std::string, std::unique_ptr<OpenedLibrary>>& libraryCache() {
    static std::map<std::string, std::unique_ptr<OpenedLibrary>> c;
    return c;
}

std::string resolveDb(const QString& dbPath) {
    if (!dbPath.isEmpty()) {
        if (!QFileInfo::exists(dbPath))
            throw InputError("--db", dbPath.toStdString(), "no such database file");
        return dbPath.toStdString();
    }
    return ensureDemoDatabase();
}

const laminate::MaterialLibrary& libraryOf(const std::string& path, db::Database& d) {
    auto& slot = libraryCache()[path];
    if (!slot)
        slot = std::make_unique<OpenedLibrary>(
            OpenedLibrary{db::MaterialRepository(d.connection()).library()});
    return slot->materials;
}

}  // namespace

std::string ensureDemoDatabase() {
    const std::string path = db::defaultDemoDatabasePath();
    if (!QFileInfo::exists(QString::fromStdString(path)))
        db::buildDemoDatabase(path, framesDirBesideSourceTree(), nullptr);
    return path;
}

SpecimenSource lookupSpecimen(const QString& code, const QString& dbPath) {
    const std::string path = resolveDb(dbPath);
    db::OpenOptions opts;
    // Analyses only read: a read-only file or folder works, nothing is migrated, and runs a
    // live session is logging are left alone.
    opts.readOnly = true;
    db::Database d(path, opts);
    auto s = db::SpecimenRepository(d.connection()).find(code.toStdString());
    if (!s) throw InputError("specimen", code.toStdString(), "is not in the database " + path);
    return {*s, &libraryOf(path, d), path};
}

const laminate::MaterialLibrary& lookupMaterials(const QString& dbPath) {
    if (dbPath.isEmpty()) return laminate::MaterialLibrary::bundled();
    const std::string path = resolveDb(dbPath);
    db::OpenOptions opts;
    // Analyses only read: a read-only file or folder works, nothing is migrated, and runs a
    // live session is logging are left alone.
    opts.readOnly = true;
    db::Database d(path, opts);
    return libraryOf(path, d);
}

}  // namespace flutter::app
