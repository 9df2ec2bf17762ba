#include "ui/support/LabFixture.h"

#include "db/DemoDatabase.h"
#include "ui/editors/EntityForm.h"

#include <QDir>
#include <QFile>
#include <QSettings>

namespace flutter::ui::test {

QString demoDatabaseCopy(QTemporaryDir& dir) {
    static QTemporaryDir master;
    static QString built;
    if (built.isEmpty()) {
        built = master.filePath("demo-master.flab");
        const QString frames = QString(FLUTTERLAB_SHARED_DIR) + "/data/mcalister";
        std::vector<std::string> notes;
        db::buildDemoDatabase(built.toStdString(),
                              QDir(frames).exists() ? frames.toStdString() : "", &notes);
    }
    const QString copy = dir.filePath("demo.flab");
    QFile::remove(copy);
    QFile::copy(built, copy);
    QFile(copy).setPermissions(QFile::ReadOwner | QFile::WriteOwner);
    return copy;
}

void LabFixture::SetUp() {
    ASSERT_TRUE(dir_.isValid());
    const QString db = demoDatabaseCopy(dir_);
    qputenv("FLUTTERLAB_DEMO_DB", db.toUtf8());
    QSettings().remove("lastDatabase");
    window_ = std::make_unique<LabWindow>();
    QString error;
    ASSERT_TRUE(window_->openInitialDatabase(&error)) << error.toStdString();
}

void LabFixture::TearDown() {
    window_.reset();
    QSettings().remove("lastDatabase");
}

void fill(EntityForm& form, const QString& key, const QString& value) {
    ASSERT_NE(form.field(key), nullptr) << key.toStdString();
    form.setValue(key, value);
}

}  // namespace flutter::ui::test
