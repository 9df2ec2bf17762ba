// The desktop application on a PostgreSQL server database (docs/database.md, "PostgreSQL"): the
// window opens a connection string as it opens a file, shows the server's records in its tree,
// remembers the connection string (never a password: the opening refuses one), and sees what
// another station writes.
#include "db/Database.h"
#include "db/DatabaseCopy.h"
#include "db/PgCluster.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "ui/data/DatabaseSession.h"
#include "ui/support/LabFixture.h"

#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>

using namespace flutter;
using namespace flutter::ui;

namespace {

class LabServer : public test::LabFixture {
protected:
    void SetUp() override {
        REQUIRE_POSTGRES();
        LabFixture::SetUp();
    }
};

}  // namespace

TEST_F(LabServer, OpensAServerDatabaseShowsItsRecordsAndSeesAnotherStationsWrites) {
    const std::string target = dbtest::PgCluster::newDatabase("ui_open");
    const std::string file = window().session().database().path();
    db::copyDatabase(file, target);  // the demo's records onto the server
    QString error;
    ASSERT_TRUE(window().openDatabase(QString::fromStdString(target), false, &error))
        << error.toStdString();
    auto& session = window().session();
    EXPECT_EQ(session.database().connection().backend(), db::Backend::Postgres);
    EXPECT_EQ(QSettings().value("lastDatabase").toString().toStdString(), target);
    const auto specimens = db::SpecimenRepository(session.database().connection()).all();
    ASSERT_FALSE(specimens.empty());
    for (const auto& s : specimens) {
        const auto id = db::SpecimenRepository(session.database().connection()).idOf(s.code);
        EXPECT_TRUE(window().projectModel().find(NodeKind::Specimen, id).isValid()) << s.code;
    }
    // A password in the connection string is refused and never shown.
    EXPECT_FALSE(
        window().openDatabase("postgresql://lab:s3cret@localhost/flutterlab", false, &error));
    EXPECT_FALSE(error.contains("s3cret")) << error.toStdString();
    EXPECT_FALSE(window().statusBar()->currentMessage().contains("s3cret"));
    EXPECT_EQ(window().session().database().connection().backend(), db::Backend::Postgres)
        << "a refused opening keeps the open database";
    // Another station adds a series: the next poll shows it, and says why the tree changed.
    QSignalSpy changed(&session, &DatabaseSession::changed);
    session.pollExternalChanges();
    EXPECT_EQ(changed.count(), 0) << "nobody else wrote";
    std::int64_t added = 0;
    {
        db::Database other(target);
        lab::TestSeries s;
        s.name = "logged at the tunnel station";
        s.specimenCode = specimens.front().code;
        s.kind = lab::SeriesKind::ConstantRootAngle;
        added = db::SeriesRepository(other.connection()).insert(s);
    }
    session.pollExternalChanges();
    EXPECT_EQ(changed.count(), 1);
    EXPECT_TRUE(window().projectModel().find(NodeKind::TestSeries, added).isValid());
    EXPECT_TRUE(window().statusBar()->currentMessage().contains("Another program changed"));
    // The window's own write is not another station's.
    lab::TestSeries mine;
    mine.name = "logged here";
    mine.specimenCode = specimens.front().code;
    db::SeriesRepository(session.database().connection()).insert(mine);
    session.notifyChanged();
    const int before = changed.count();
    session.pollExternalChanges();
    EXPECT_EQ(changed.count(), before) << "our own write was taken for another station's";
}
