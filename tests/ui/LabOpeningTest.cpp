// Opening a database (docs/ui/application.md "Database", docs/cli.md): `flutterlab FILE.flab` and
// `flutterlab --db FILE.flab` start the desktop application on that file, a missing file is
// refused (exit 2, a message on stderr saying how to create one, no window), the title bar names
// the open database, and File ▸ Save copy (Ctrl+Shift+S) adds `.flab` to a bare name.
#include "db/Database.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "ui/data/DatabaseSession.h"
#include "ui/project/PropertiesPanel.h"
#include "ui/support/LabFixture.h"

#include <QAction>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTreeView>

#include <sys/wait.h>
#include <unistd.h>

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

// A run a crashed session left `running` (its owner a process that has ended) is marked
// aborted "interrupted" on opening, and the window says so, naming the run and its series.
TEST_F(LabOpening, RunsLeftRunningByAProgramThatEndedAreListedOnOpening) {
    const QString other = dir_.filePath("after-the-crash.flab");
    ASSERT_TRUE(QFile::copy(window().session().path(), other));
    QFile(other).setPermissions(QFile::ReadOwner | QFile::WriteOwner);
    std::int64_t id = 0;
    std::string series;
    {
        db::Database d(other.toStdString());
        auto& c = d.connection();
        const auto all = db::SeriesRepository(c).forSpecimen("W-0290");
        ASSERT_FALSE(all.empty());
        series = all.front().name;
        lab::WindTunnelRun r;
        r.seriesId = all.front().id;
        r.sequence = 50;
        r.startedAt = lab::nowIso();
        r.status = lab::RunStatus::Running;
        r.velocity = 21;
        id = db::RunRepository(c).insert(r, false);
        const pid_t child = ::fork();  // a pid that has ended
        if (child == 0) ::_exit(0);
        int status = 0;
        ::waitpid(child, &status, 0);
        const std::string self = db::processOwner();
        db::Statement(c, "UPDATE runs SET owner = ? WHERE id = ?")
            .bindAll(self.substr(0, self.rfind(':') + 1) + std::to_string(child), id)
            .run();
    }
    QString error;
    ASSERT_TRUE(window().openDatabase(other, false, &error)) << error.toStdString();
    const QString notice = window().openNotice();
    EXPECT_TRUE(notice.contains("marked aborted (interrupted)")) << notice.toStdString();
    EXPECT_TRUE(
        notice.contains(QString("run 50 of series '%1'").arg(QString::fromStdString(series))))
        << notice.toStdString();
    const auto r = db::RunRepository(window().session().database().connection()).find(id);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, lab::RunStatus::Aborted);
    EXPECT_EQ(r->abortReason, "interrupted");
    // Properties name the reason of the run selected in the tree.
    window().projectTree().setCurrentIndex(window().projectModel().find(NodeKind::Run, id));
    EXPECT_EQ(window().properties().valueOf("Abort reason"), "interrupted");
    // Opening the same file again has nothing to say.
    ASSERT_TRUE(window().openDatabase(other, false, &error));
    EXPECT_TRUE(window().openNotice().isEmpty());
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

// Quitting (or opening another database) with a run this program saved `running` asks what to
// do: Cancel keeps the window and the run; Abort finishes it with the reason given; Complete
// completes it. The question is answered here as the user would.
TEST_F(LabOpening, QuittingWithARunningRunAsksToCompleteOrAbortIt) {
    auto& c = window().session().database().connection();
    const auto series = db::SeriesRepository(c).forSpecimen("W-0290").front();
    auto running = [&](int seq) {
        lab::WindTunnelRun r;
        r.seriesId = series.id;
        r.sequence = seq;
        r.startedAt = lab::nowIso();
        r.status = lab::RunStatus::Running;
        r.velocity = 22;
        return db::RunRepository(c).insert(r, false);
    };
    const auto a = running(60);
    QStringList asked;
    LabWindow::RunningRunsChoice answer = LabWindow::RunningRunsChoice::Cancel;
    window().setRunningRunsQuestion([&](const QStringList& runs, QString* reason) {
        asked = runs;
        *reason = "tunnel tripped";
        return answer;
    });
    window().show();
    EXPECT_FALSE(window().close());  // cancelled: the window stays
    EXPECT_TRUE(window().isVisible());
    ASSERT_EQ(asked.size(), 1);
    EXPECT_TRUE(asked[0].contains("run 60 of series")) << asked[0].toStdString();
    EXPECT_EQ(db::RunRepository(c).find(a)->status, lab::RunStatus::Running);
    answer = LabWindow::RunningRunsChoice::Abort;
    EXPECT_TRUE(window().close());
    auto r = db::RunRepository(c).find(a);
    EXPECT_EQ(r->status, lab::RunStatus::Aborted);
    EXPECT_EQ(r->abortReason, "tunnel tripped");
    EXPECT_FALSE(r->endedAt.empty());
    // Opening another database asks too; Complete completes.
    const auto b = running(61);
    answer = LabWindow::RunningRunsChoice::Complete;
    const QString other = dir_.filePath("next.flab");
    ASSERT_TRUE(QFile::copy(window().session().path(), other));
    QFile(other).setPermissions(QFile::ReadOwner | QFile::WriteOwner);
    const QString first = window().session().path();
    ASSERT_TRUE(window().openDatabase(other, false));
    db::Database d(first.toStdString());
    EXPECT_EQ(db::RunRepository(d.connection()).find(b)->status, lab::RunStatus::Complete);
}
