// Opening a database (docs/ui/application.md "Database", docs/cli.md): `flutterlab FILE.flab` and
// `flutterlab --db FILE.flab` start the desktop application on that file, a missing file is
// refused (exit 2, a message on stderr saying how to create one, no window), the title bar names
// the open database, and File ▸ Save copy (Ctrl+Shift+S) adds `.flab` to a bare name.
#include "db/Database.h"
#include "db/SpecimenRepository.h"
#include "ui/data/DatabaseSession.h"
#include "ui/support/LabFixture.h"

#include <QAction>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>

using namespace flutter;
using namespace flutter::ui;

namespace {

using LabOpening = test::LabFixture;

struct Finished {
    bool exited = false;
    int code = -1;
    QString err;
};

// The built flutterlab with args, offscreen, its settings in dir (never the user's); waits up
// to `waitMs` for it to end.
Finished runFlutterlab(const QStringList& args, const QString& dir, QProcess& p, int waitMs) {
    auto env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    env.insert("XDG_CONFIG_HOME", dir);
    env.insert("FLUTTERLAB_DEMO_DB", dir + "/never-built-demo.flab");
    p.setProcessEnvironment(env);
    p.start(FLUTTERLAB_BINARY, args);
    Finished f;
    if (!p.waitForStarted(20000)) return f;
    f.exited = p.waitForFinished(waitMs);
    if (f.exited) {
        f.code = p.exitCode();
        f.err = QString::fromLocal8Bit(p.readAllStandardError());
    }
    return f;
}

}  // namespace

TEST_F(LabOpening, TitleBarNamesTheOpenDatabase) {
    EXPECT_TRUE(window().windowTitle().contains("demo.flab"))
        << window().windowTitle().toStdString();
    const QString other = dir_.filePath("wednesday-tunnel.flab");
    ASSERT_TRUE(QFile::copy(window().session().path(), other));
    QFile(other).setPermissions(QFile::ReadOwner | QFile::WriteOwner);
    QString error;
    ASSERT_TRUE(window().openDatabase(other, false, &error)) << error.toStdString();
    EXPECT_TRUE(window().windowTitle().contains("wednesday-tunnel.flab"));
    EXPECT_FALSE(window().windowTitle().contains("demo.flab"));
}

TEST_F(LabOpening, SaveCopyHasCtrlShiftSAndAddsTheFlabExtension) {
    // Bound explicitly (QKeySequence::SaveAs is empty on plain X11), and no other action has it.
    const QKeySequence ctrlShiftS(Qt::CTRL | Qt::SHIFT | Qt::Key_S);
    EXPECT_EQ(window().saveCopyAction()->shortcut(), ctrlShiftS);
    int bound = 0;
    for (const QAction* a : window().findChildren<QAction*>())
        bound += a->shortcuts().contains(ctrlShiftS) ? 1 : 0;
    EXPECT_EQ(bound, 1);

    const QString bare = dir_.filePath("tuesday");
    QString error;
    ASSERT_TRUE(window().saveCopy(bare, &error)) << error.toStdString();
    EXPECT_FALSE(QFileInfo::exists(bare));
    ASSERT_TRUE(QFileInfo::exists(bare + ".flab"));
    db::Database copy((bare + ".flab").toStdString(), {});
    EXPECT_EQ(db::SpecimenRepository(copy.connection()).all().size(),
              db::SpecimenRepository(window().session().database().connection()).all().size());
    // A name that already says it is a database keeps its name.
    const QString sqlite = dir_.filePath("thursday.sqlite");
    ASSERT_TRUE(window().saveCopy(sqlite, &error)) << error.toStdString();
    EXPECT_TRUE(QFileInfo::exists(sqlite));
    EXPECT_FALSE(QFileInfo::exists(sqlite + ".flab"));
    EXPECT_EQ(withDatabaseSuffix(dir_.filePath("lab.v2")), dir_.filePath("lab.v2.flab"));
}

TEST(LabOpeningCli, AMissingDatabaseIsRefusedWithHowToCreateOne) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString missing = dir.filePath("no-such-lab.flab");
    for (const QStringList& args : {QStringList{missing}, QStringList{"--db", missing}}) {
        QProcess p;
        const Finished f = runFlutterlab(args, dir.path(), p, 30000);
        ASSERT_TRUE(f.exited) << args.join(' ').toStdString();
        EXPECT_EQ(f.code, 2) << args.join(' ').toStdString();
        EXPECT_TRUE(f.err.contains(missing)) << f.err.toStdString();
        EXPECT_TRUE(f.err.contains("New database")) << f.err.toStdString();
        EXPECT_TRUE(f.err.contains("flutterlab db demo --db")) << f.err.toStdString();
        EXPECT_FALSE(QFileInfo::exists(missing));  // the GUI never creates one from a typo
    }
}

TEST(LabOpeningCli, AnExistingDatabaseStartsTheApplication) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString db = test::demoDatabaseCopy(dir);
    for (const QStringList& args : {QStringList{db}, QStringList{"--db", db}}) {
        QProcess p;
        // A refusal ends at once; the application runs until it is closed.
        const Finished f = runFlutterlab(args, dir.path(), p, 4000);
        EXPECT_FALSE(f.exited) << args.join(' ').toStdString() << " exit " << f.code << ": "
                               << f.err.toStdString();
        p.kill();
        p.waitForFinished(10000);
    }
    // A file that is not a database: refused, said, no window.
    const QString notes = dir.filePath("notes.flab");
    QFile f(notes);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("run 9: flutter at 37 m/s, see logbook\n");
    f.close();
    QProcess p;
    const Finished r = runFlutterlab({notes}, dir.path(), p, 30000);
    ASSERT_TRUE(r.exited);
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(r.err.contains("cannot open the database")) << r.err.toStdString();
}
