// Schema version 6: the modes identified from a run's time history, stored with the run
// (RunIdentificationRepository): stored exactly, read back by the series' damping trend in place
// of a new identification (the same trend to the last bit), replaced by a new one, removed when
// the history changes, refused whole when a rule is broken, and the migration 5 -> 6.
#include "Fixtures.h"
#include "TestDb.h"
#include "core/common/Error.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/Migrations.h"
#include "db/RunIdentificationRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesMargin.h"
#include "db/SeriesRepository.h"
#include "db/SimulatedCampaign.h"
#include "db/TimeHistoryRepository.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <memory>

using namespace flutter;
using namespace flutter::db;

namespace {

std::int64_t scalar(Connection& c, const char* sql) {
    Statement st(c, sql);
    st.step();
    return st.getInt(0);
}

class StoredIdentification : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        demo_ = std::make_unique<dbtest::TempFile>("stored-identification-demo");
        buildDemoDatabase(demo_->path, "", nullptr);
    }
    static void TearDownTestSuite() { demo_.reset(); }
    void SetUp() override {
        file_ = std::make_unique<dbtest::TempFile>("stored-identification");
        std::filesystem::copy_file(demo_->path, file_->path);
        db_ = std::make_unique<Database>(file_->path);
    }
    Connection& c() { return db_->connection(); }
    std::int64_t series() {
        const auto s = SeriesRepository(c()).find(demoTurbulenceSeries().name);
        EXPECT_TRUE(s);
        return s ? s->id : 0;
    }
    static aeroelastic::AeroelasticConfig config() {
        aeroelastic::AeroelasticConfig cfg;
        cfg.modes = 2;
        cfg.cubicStiffening = true;
        return cfg;
    }
    SeriesMargin analyse(bool store, bool useStored) {
        SeriesMarginOptions o;
        o.store = store;
        o.useStored = useStored;
        return analyzeSeriesMargin(c(), series(), config(), o);
    }
    static std::unique_ptr<dbtest::TempFile> demo_;
    std::unique_ptr<dbtest::TempFile> file_;
    std::unique_ptr<Database> db_;
};
std::unique_ptr<dbtest::TempFile> StoredIdentification::demo_;

void expectSameModes(const signal::ModalIdentification& a, const signal::ModalIdentification& b) {
    ASSERT_EQ(a.modes.size(), b.modes.size());
    EXPECT_EQ(a.status.code, b.status.code);
    EXPECT_EQ(a.channels, b.channels);
    EXPECT_EQ(a.analysisRateHz, b.analysisRateHz);
    for (size_t k = 0; k < a.modes.size(); ++k) {
        const auto &x = a.modes[k], &y = b.modes[k];
        SCOPED_TRACE(x.label);
        EXPECT_EQ(x.label, y.label);
        EXPECT_EQ(x.found, y.found);
        EXPECT_EQ(x.reason, y.reason);
        EXPECT_EQ(x.frequencyHz, y.frequencyHz);
        EXPECT_EQ(x.dampingRatio, y.dampingRatio);
        EXPECT_EQ(x.frequencySE, y.frequencySE);
        EXPECT_EQ(x.dampingSE, y.dampingSE);
        EXPECT_EQ(x.dampingHalfWidth, y.dampingHalfWidth);
        EXPECT_EQ(x.stableOrders, y.stableOrders);
        EXPECT_EQ(x.modelOrder, y.modelOrder);
    }
}

}  // namespace

// Stored once, the identifications are read back instead of identified again, and the damping
// trend's extrapolated onset is the same to the last bit.
TEST_F(StoredIdentification, StoredModesGiveTheSameTrendAsIdentifyingAgain) {
    const auto fresh = analyse(/*store=*/true, /*useStored=*/false);
    ASSERT_EQ(fresh.runs.size(), 5u);
    EXPECT_EQ(RunIdentificationRepository(c()).forSeries(series()).size(), 5u);
    const auto stored = analyse(false, true);
    ASSERT_EQ(stored.runs.size(), fresh.runs.size());
    for (size_t i = 0; i < fresh.runs.size(); ++i) {
        EXPECT_FALSE(fresh.runs[i].fromStore);
        EXPECT_TRUE(stored.runs[i].fromStore);
        expectSameModes(fresh.runs[i].identification, stored.runs[i].identification);
    }
    ASSERT_TRUE(fresh.predicted() && stored.predicted());
    EXPECT_EQ(fresh.predicted()->velocity, stored.predicted()->velocity);
    EXPECT_EQ(fresh.predicted()->lowerVelocity, stored.predicted()->lowerVelocity);
    // With another coverage the stored ones (made at 0.95) are not used.
    SeriesMarginOptions o;
    o.coverage = 0.9;
    for (const auto& r : analyzeSeriesMargin(c(), series(), config(), o).runs)
        EXPECT_FALSE(r.fromStore);
}

// The stored record keeps the stabilisation evidence and the bands the modes were looked for in.
TEST_F(StoredIdentification, RecordKeepsBandsAndStableOrders) {
    const auto m = analyse(true, false);
    const auto s = RunIdentificationRepository(c()).forRun(m.runs.front().runId);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->method, signal::IdentificationMethod::CovarianceSsi);
    ASSERT_EQ(s->modes.size(), 2u);
    const auto io = identificationOptions(m.runs.front().model, SeriesMarginOptions{});
    for (size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(s->modes[k].bandMinHz, io.modes[k].minHz);
        EXPECT_EQ(s->modes[k].bandMaxHz, io.modes[k].maxHz);
    }
    const auto& t = s->modes[1];
    ASSERT_TRUE(t.found);
    EXPECT_GE(int(t.stableOrders.size()), io.minStableOrders);
    EXPECT_GE(t.frequencyHz, t.minFrequencyHz);
    EXPECT_LE(t.frequencyHz, t.maxFrequencyHz);
    EXPECT_GT(t.frequencyHz, t.bandMinHz);
    EXPECT_LT(t.frequencyHz, t.bandMaxHz);
}

// An identification describes the samples it came from: a new chunk, a replaced or an added
// channel removes it; storing again replaces it; deleting the run removes it.
TEST_F(StoredIdentification, ChangingTheHistoryRemovesTheIdentification) {
    const auto m = analyse(true, false);
    RunIdentificationRepository repo(c());
    const auto a = m.runs[0].runId, b = m.runs[1].runId, d = m.runs[2].runId;
    ASSERT_TRUE(repo.forRun(a) && repo.forRun(b) && repo.forRun(d));
    lab::TimeHistory extra;
    extra.runId = a;
    extra.channel = "accelerometer";
    extra.unit = "V";
    extra.sampleRate = 1000;
    extra.samples = {0.0, 0.1, 0.2};
    TimeHistoryRepository(c()).store(extra);
    EXPECT_FALSE(repo.forRun(a));
    EXPECT_TRUE(repo.forRun(b));
    // Storing again replaces: one identification per run.
    repo.store(*repo.forRun(b));
    EXPECT_EQ(scalar(c(), "SELECT count(*) FROM run_identifications"), 4);
    EXPECT_EQ(scalar(c(), "SELECT count(*) FROM run_modes"), 8);
    {
        Statement st(c(), "DELETE FROM time_histories WHERE run_id = ?");
        st.bind(1, b);
        st.run();
    }
    EXPECT_FALSE(repo.forRun(b));
    {
        Statement st(c(), "DELETE FROM runs WHERE id = ?");
        st.bind(1, d);
        st.run();
    }
    EXPECT_FALSE(repo.forRun(d));
    EXPECT_EQ(scalar(c(), "SELECT count(*) FROM run_modes"), 4);
}

// A record that breaks a rule is refused naming the field, the value and the rule, and nothing
// of it is written (the run's earlier identification stays).
TEST_F(StoredIdentification, BrokenRecordsAreRefusedWhole) {
    const auto m = analyse(true, false);
    RunIdentificationRepository repo(c());
    const auto good = *repo.forRun(m.runs[0].runId);
    const auto before = scalar(c(), "SELECT count(*) FROM run_modes");
    auto expectRefused = [&](lab::RunIdentification r, const std::string& words) {
        const std::string e = dbtest::errorOf([&] { repo.store(r); });
        EXPECT_NE(e.find(words), std::string::npos) << e << " (expected: " << words << ")";
        EXPECT_EQ(scalar(c(), "SELECT count(*) FROM run_modes"), before);
        EXPECT_TRUE(repo.forRun(good.runId));
    };
    auto r = good;
    r.coverage = 1.0;
    expectRefused(r, "coverage = 1: must lie in (0, 1)");
    r = good;
    r.modes[1].frequencyHz = 0;
    expectRefused(r, "mode '1T' frequency [Hz] = 0: must be positive for a mode found");
    r = good;
    r.modes[1].dampingSE = -1e-3;
    expectRefused(r, "must not be negative");
    r = good;
    r.modes[1].label = "1B";
    expectRefused(r, "must be unique within an identification");
    r = good;
    r.modes[0].stableOrders = {8, 4};
    expectRefused(r, "must be positive and ascending");
    r = good;
    r.runId = 99999;
    expectRefused(r, "run id = 99999: is not in the database");
}

TEST(StoredIdentificationRules, RunWithoutAHistoryAndOrderTextAreRefused) {
    dbtest::TempFile f("stored-identification-nohistory");
    Database d(f.path);
    auto& c = d.connection();
    dbtest::fillBundled(c);
    const auto sid = SeriesRepository(c).insert(dbtest::series("W-0290", "no histories"));
    const auto rid = RunRepository(c).insert(dbtest::run(sid, 1));
    lab::RunIdentification r;
    r.runId = rid;
    r.status = SolverReason::NoSolution;
    r.statusReason = "no mode identified";
    r.channels = {"torsion"};
    r.sampleRateHz = r.analysisRateHz = 1000;
    const std::string e = dbtest::errorOf([&] { RunIdentificationRepository(c).store(r); });
    EXPECT_NE(e.find("has no stored time history"), std::string::npos) << e;
    EXPECT_EQ(lab::parseOrders("orders", "2,4,16"), (std::vector<int>{2, 4, 16}));
    EXPECT_TRUE(lab::parseOrders("orders", "").empty());
    for (const char* bad : {"2,,4", "2;4", "-2", "2,", "1e3"})
        EXPECT_THROW(lab::parseOrders("orders", bad), InputError) << bad;
}

// A version-5 database with recorded runs migrates to 6: the new tables, empty, and the data as
// it was.
TEST(SchemaV6Migration, FromVersionFiveKeepsTheHistoriesAndAddsEmptyTables) {
    dbtest::TempFile f("schema-v5-to-v6");
    std::int64_t rid = 0;
    {
        Connection c(f.path);
        migrateTo(c, 5);
        Statement m(c, "INSERT INTO materials(name, kind, e_pa, nu, g_pa, density_kg_m3, status,"
                       " sw_version, written_at) VALUES ('alloy of version 5', 'isotropic', 7e10, "
                       "0.33, 2.6e10,"
                       " 2700, 'nominal', 'v5', '2026-01-01T00:00:00Z')");
        m.run();
        EXPECT_EQ(c.userVersion(), 5);
        EXPECT_EQ(scalar(c, "SELECT count(*) FROM sqlite_master WHERE name = 'run_modes'"), 0);
    }
    Database d(f.path);
    EXPECT_EQ(d.migratedFrom(), 5);
    EXPECT_EQ(d.schemaVersion(), kLatestSchemaVersion);
    auto& c = d.connection();
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM materials WHERE name = 'alloy of version 5'"), 1);
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM run_identifications"), 0);
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM run_modes"), 0);
    dbtest::fillBundled(c);
    const auto sid = SeriesRepository(c).insert(dbtest::series("W-0290", "after migration"));
    rid = RunRepository(c).insert(dbtest::run(sid, 1));
    EXPECT_GT(rid, 0);
}
