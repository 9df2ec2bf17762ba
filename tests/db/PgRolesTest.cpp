// The roles of a server database (db/postgresql-roles.sql, docs/database.md "Roles"): what
// each may write, and the refusals naming the action, the user and the role.
#include "Fixtures.h"
#include "PgCluster.h"
#include "TestDb.h"

#include "core/common/Error.h"
#include "db/Database.h"
#include "db/PredictionCache.h"

#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::db;

namespace {

std::string as(const std::string& conninfo, const std::string& user) {
    return conninfo + " user=" + user;
}

}  // namespace

TEST(PgRoles, EachRoleWritesWhatItMayAndARefusalNamesActionUserAndRole) {
    REQUIRE_POSTGRES();
    const std::string t = dbtest::PgCluster::newDatabase("roles");
    std::int64_t seriesId = 0;
    {
        OpenOptions init;
        init.initServer = true;
        Database db(t, init);  // as the cluster's superuser, the database's owner
        dbtest::fillBundled(db.connection());
        seriesId = SeriesRepository(db.connection()).insert(dbtest::series("W-0290", "alpha"));
    }
    // The documented SQL, as the owner runs it (psql -f), then one person per role.
    const std::string sql =
        dbtest::slurp(std::string(FLUTTERLAB_SOURCE_DIR) + "/db/postgresql-roles.sql");
    ASSERT_FALSE(sql.empty());
    dbtest::PgCluster::exec(sql, t);
    dbtest::PgCluster::exec("CREATE ROLE ana LOGIN IN ROLE flutterlab_operator;"
                            "CREATE ROLE bo LOGIN IN ROLE flutterlab_analyst;"
                            "CREATE ROLE cy LOGIN IN ROLE flutterlab_admin");
    // The operator logs runs, not calibrations.
    {
        Database db(as(t, "ana"));
        auto& c = db.connection();
        EXPECT_GT(RunRepository(c).insert(dbtest::run(seriesId, 1)), 0);
        try {
            CalibrationRepository(c).insert(dbtest::calibration("W-0290", 0.01));
            ADD_FAILURE() << "an operator stored a calibration";
        } catch (const DbError& e) {
            const std::string w = e.what();
            EXPECT_EQ(e.sqlState(), "42501");
            EXPECT_NE(w.find("refuses INSERT to user ana (flutterlab_operator)"), std::string::npos)
                << w;
            EXPECT_NE(w.find("calibrations"), std::string::npos) << w;
        }
    }
    // The analyst writes a series' model options and the prediction cache, nothing else.
    {
        Database db(as(t, "bo"));
        auto& c = db.connection();
        auto s = *SeriesRepository(c).find("alpha");
        s.modelOptionsJson = R"({"aero":"onera","modes":4})";
        s.rowVersion = SeriesRepository(c).update(s);
        EXPECT_EQ(SeriesRepository(c).find("alpha")->modelOptionsJson, s.modelOptionsJson);
        PredictionCache(c).put("flutter", Json::parse(R"({"v":1})"), Json::parse(R"({"vf":2})"));
        s.name = "renamed by an analyst";
        const std::string e1 = dbtest::errorOf([&] { SeriesRepository(c).update(s); });
        EXPECT_NE(e1.find("refuses UPDATE to user bo (flutterlab_analyst)"), std::string::npos)
            << e1;
        EXPECT_NE(e1.find("other than its model options"), std::string::npos) << e1;
        const std::string e2 =
            dbtest::errorOf([&] { RunRepository(c).insert(dbtest::run(seriesId, 2)); });
        EXPECT_NE(e2.find("refuses INSERT to user bo (flutterlab_analyst)"), std::string::npos)
            << e2;
        EXPECT_EQ(RunRepository(c).forSeries(seriesId).size(), 1u);
    }
    // The admin stores calibrations.
    {
        Database db(as(t, "cy"));
        EXPECT_GT(
            CalibrationRepository(db.connection()).insert(dbtest::calibration("W-0290", 0.01)), 0);
    }
}
