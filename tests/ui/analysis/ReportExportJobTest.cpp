// The GUI's report job (File ▸ Export ▸ Report, ui/analysis/ReportExportJob.h) only reads: it
// opens the file read-only (db::OpenOptions::readOnly), so it writes a report from a database
// whose file and folder are read-only, and leaves the file as it was: its bytes and mtime, and
// no -wal or -shm file beside it. A read-only folder does not stop root, so as root the job
// runs in a child process of this test binary as uid/gid 65534 (setpriv(1)); without setpriv
// the test is skipped.
#include "ui/analysis/ReportExportJob.h"
#include "ui/support/LabFixture.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

using namespace flutter;
using namespace flutter::ui;

namespace {

const char* kSeries = "SIMULATED W-0290 root angle 2 deg";
const char* kDbVar = "FLUTTERLAB_REPORT_JOB_DB";
const char* kOutVar = "FLUTTERLAB_REPORT_JOB_OUT";

struct FileState {
    QByteArray bytes;
    long long mtimeNs = 0;
};
FileState stateOf(const QString& path) {
    struct stat st {};
    ::stat(path.toLocal8Bit().constData(), &st);
    QFile f(path);
    f.open(QIODevice::ReadOnly);
    return {f.readAll(), st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec};
}

// The job as the window runs it: started, waited for; its error when it fails.
QString runJob(const QString& db, const QString& out) {
    ReportExportJob job;
    bool ok = false;
    QString error = "the job did not finish";
    QObject::connect(
        &job, &ReportExportJob::finished,
        [&](bool done, const QStringList&, const QString& e) { ok = done, error = e; });
    QString refusal;
    if (!job.start(db, {ReportScope::Series, kSeries}, ReportFormat::Html, out,
                   {"2026-12-18", "lab.flab", "0"}, &refusal))
        return refusal;
    job.waitForIdle();
    return ok ? QString() : error;
}

}  // namespace

// Run by the test below in a child process (its environment names the files); skipped else.
TEST(ReportJobReadOnly, ChildProcess) {
    if (qEnvironmentVariableIsEmpty(kDbVar)) GTEST_SKIP() << "run by ReadOnlyDatabase";
    const QString error = runJob(qEnvironmentVariable(kDbVar), qEnvironmentVariable(kOutVar));
    EXPECT_TRUE(error.isEmpty()) << error.toStdString();
}

TEST(ReportJobReadOnly, ReadOnlyDatabaseGivesTheReportAndStaysAsItWas) {
    const bool root = ::geteuid() == 0;
    if (root && QProcess::execute(
                    "setpriv", {"--reuid=65534", "--regid=65534", "--clear-groups", "true"}) != 0)
        GTEST_SKIP() << "root without setpriv: a read-only folder would not stop writes";
    QTemporaryDir tmp;
    const QString demo = test::demoDatabaseCopy(tmp);
    const QString ro = tmp.filePath("ro"), out = tmp.filePath("out");
    ASSERT_TRUE(QDir().mkpath(ro) && QDir().mkpath(out));
    const QString db = ro + "/lab.flab", report = out + "/report.html";
    ASSERT_TRUE(QFile::copy(demo, db));
    // Readable and passable by anyone, writable by no one (the output folder by all).
    ::chmod(tmp.path().toLocal8Bit().constData(), 0755);
    ::chmod(out.toLocal8Bit().constData(), 0777);
    ::chmod(db.toLocal8Bit().constData(), 0444);
    ::chmod(ro.toLocal8Bit().constData(), 0555);
    const FileState before = stateOf(db);
    QString error;
    if (root) {
        QProcess child;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(kDbVar, db);
        env.insert(kOutVar, report);
        env.insert("QT_QPA_PLATFORM", "offscreen");
        env.insert("HOME", out);
        child.setProcessEnvironment(env);
        child.start("setpriv", {"--reuid=65534", "--regid=65534", "--clear-groups",
                                QCoreApplication::applicationFilePath(),
                                "--gtest_filter=ReportJobReadOnly.ChildProcess"});
        ASSERT_TRUE(child.waitForFinished(120000));
        if (child.exitCode() != 0)
            error = QString::fromLocal8Bit(child.readAllStandardOutput() +
                                           child.readAllStandardError());
    } else {
        error = runJob(db, report);
    }
    ::chmod(ro.toLocal8Bit().constData(), 0755);  // the temporary folder can go again
    EXPECT_TRUE(error.isEmpty()) << error.toStdString();
    ASSERT_TRUE(QFileInfo(report).size() > 0) << "no report written";
    QFile f(report);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_TRUE(f.readAll().contains(kSeries));
    const FileState after = stateOf(db);
    EXPECT_TRUE(after.bytes == before.bytes) << "the database file changed";
    EXPECT_EQ(after.mtimeNs, before.mtimeNs);
    EXPECT_FALSE(QFileInfo::exists(db + "-wal"));
    EXPECT_FALSE(QFileInfo::exists(db + "-shm"));
}
