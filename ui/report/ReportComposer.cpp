#include "ui/report/ReportComposer.h"

#include "core/aeroelastic/AeroelasticModel.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/correlation/CorrelationNotes.h"
#include "core/io/Json.h"
#include "db/AirfoilRepository.h"
#include "db/CalibrationRepository.h"
#include "db/Database.h"
#include "db/DatabaseCopy.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"
#include "flutterlab/Version.h"
#include "ui/analysis/ModelOptions.h"
#include "ui/common/Provenance.h"
#include "ui/plots/PlotKinds.h"
#include "ui/report/Comparison.h"
#include "ui/report/ReportSections.h"
#include "ui/views/DampingTrend.h"

#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <algorithm>
#include <set>

namespace flutter::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

// Model options of a series (a JSON object, docs/cli/report.md) on top of model.md §6's
// defaults: the keys the GUI shows read as the GUI reads them (ModelOptions::fromJson), then
// those only the report uses; air density from the runs' mean when the options do not give one.
aeroelastic::AeroelasticConfig configFor(const lab::TestSeries& series,
                                         const std::vector<lab::WindTunnelRun>& runs,
                                         correlation::CorrelationNotes& notes,
                                         correlation::AeroelasticCorrelationOptions& solver) {
    const Json o = Json::parse(series.modelOptionsJson.empty() ? "{}" : series.modelOptionsJson);
    const std::string f = "series '" + series.name + "' model options ";
    const Json::Object& keys = o.asObject(f);
    const ModelOptions gui = ModelOptions::fromJson(o, f);
    aeroelastic::AeroelasticConfig c = gui.config();
    solver.boundary.hb.harmonics = gui.harmonics;
    solver.boundary.hb.method = aeroelastic::hbMethodFromName(gui.hbMethod);
    for (const auto& [key, v] : keys) {
        if (key == "nonlinear_aerodynamics" || key == "flutter_boundary") {
            // GUI view choices (ui/analysis/ModelOptions.h): the report always computes the
            // nonlinear predictions and the harmonic-balance boundary; say so when they differ.
            if (!v.asBool(f + key))
                notes.add(
                    "Series '" + series.name + "' has '" + key +
                    "' off in the GUI; the report computes it (nonlinear aerodynamics and the "
                    "harmonic-balance flutter boundary)");
        } else if (key == "drag")
            c.drag = v.asBool(f + key);
        else if (key == "newton_max_iterations")
            solver.boundary.newton.maxIterations = static_cast<int>(v.asNumber(f + key));
        else if (key == "ug_k_min")
            solver.boundary.ug.kMin = v.asNumber(f + key);
        else if (key == "ug_k_max")
            solver.boundary.ug.kMax = v.asNumber(f + key);
        else if (!ModelOptions::reads(key))
            notes.add("Model option '" + key + "' of series '" + series.name +
                      "' is not known and was ignored");
    }
    const SeriesAirDensity rho = seriesAirDensity(gui, runs);
    c.airDensity = rho.value;
    if (rho.assumed)
        notes.add("Assumed air density " + InputError::str(c.airDensity) + " kg/m³ for series '" +
                  series.name + "' (no run records it)");
    c.validate();
    solver.boundary.validate();
    return c;
}

// Ids as a reader counts them: "1–25", "1, 3, 5–7".
QString idRanges(std::vector<std::int64_t> ids) {
    std::sort(ids.begin(), ids.end());
    QStringList parts;
    for (std::size_t a = 0; a < ids.size();) {
        std::size_t b = a;
        while (b + 1 < ids.size() && ids[b + 1] == ids[b] + 1) ++b;
        parts << (b > a + 1 ? QString("%1–%2").arg(ids[a]).arg(ids[b])
                            : QString::number(ids[a]) +
                                  (b == a + 1 ? ", " + QString::number(ids[b]) : QString()));
        a = b + 1;
    }
    return parts.join(", ");
}

// The K22^C the model takes with cubic stiffening on: the calibration's record (value, standard
// error, the static tests it was fitted to), else the stored value and its provenance.
QString cubicTorsionText(db::Connection& c, const structure::Specimen& specimen) {
    if (const auto r = db::SpecimenRepository(c).cubicTorsionRecord(specimen.code))
        return QString("K22^C %1 ± %2 N/m³, fitted to static test%3 %4, %5 points, %6 Ritz modes")
            .arg(QString::number(r->value, 'g', 5), QString::number(r->standardError, 'g', 3),
                 r->staticTests.size() == 1 ? "" : "s", idRanges(r->staticTests))
            .arg(r->points)
            .arg(r->modes);
    if (specimen.cubicTorsionStiffness)
        return "K22^C " + QString::number(*specimen.cubicTorsionStiffness, 'g', 5) + " N/m³" +
               (specimen.cubicTorsionProvenance.empty()
                    ? QString()
                    : ", " + q(specimen.cubicTorsionProvenance));
    return "no K22^C stored with the specimen";
}

QString describe(const aeroelastic::AeroelasticConfig& c, const QString& cubicTorsion) {
    const QString cubic = c.cubicStiffening ? "on (" + cubicTorsion + ")" : QString("off");
    return QString("%1 modes, curves %2, ONERA %3, spanwise lift drop %4, finite-span reduction "
                   "%5, drag %6, "
                   "cubic stiffening %7, air density %8 kg/m³")
        .arg(c.modes)
        .arg(q(c.curveSet), q(c.oneraSet), c.spanwiseLiftDrop ? "on" : "off",
             c.finiteSpanReduction ? "on" : "off", c.drag ? "on" : "off", cubic,
             formatNumber(c.airDensity, 4));
}

QString materialText(const std::string& name, const laminate::MaterialLibrary& lib) {
    if (const auto* p = lib.findPly(name))
        return q(name) + " (" + q(laminate::toString(p->status)) + ")";
    if (const auto* f = lib.findIsotropic(name))
        return q(name) + " (" + q(laminate::toString(f->status)) + ")";
    return q(name) + " (not in the database)";
}

// What the title block names as the report's source: the file and its SHA-256, or a server
// database (host, database, schema) and the SHA-256 of its records' canonical export.
struct ReportSource {
    QString label, hashName, hash;
};

void titleBlock(ReportDocument& doc, const structure::Specimen& s,
                const laminate::MaterialLibrary& lib, const ReportSource& src,
                const QString& date) {
    auto& t = doc.titleBlock;
    t.push_back({"Specimen", q(s.code)});
    t.push_back({"Layup", q(s.layup)});
    t.push_back({"Kind", q(structure::toString(s.kind))});
    QString dims = QString("free length %1 mm, chord %2 mm")
                       .arg(formatNumber(units::mToMm(s.freeLength), 1),
                            formatNumber(units::mToMm(s.chord), 1));
    if (s.measuredThickness)
        dims += ", thickness " + formatNumber(units::mToMm(*s.measuredThickness), 3) + " mm";
    if (s.hasFairing())
        dims += QString(", fairing %1 from %2 % span")
                    .arg(q(s.fairing), formatNumber(100 * s.fairingStart, 1));
    t.push_back({"Dimensions", dims});
    t.push_back({"Ply material", materialText(s.plyMaterial, lib)});
    if (s.hasFairing()) t.push_back({"Fairing material", materialText(s.fairingMaterial, lib)});
    t.push_back({"Database", src.label});
    t.push_back({src.hashName, src.hash});
    t.push_back({"Software", QString("flutterlab %1 (git %2)").arg(kVersion, kGitHash)});
    t.push_back({"Date", date});
}

// The series the selection names (its specimen's code in `code`, empty for a series of 2-D
// frames), or every series of the selected specimen.
std::vector<lab::TestSeries> selectedSeries(db::Connection& c, const ReportSelection& sel,
                                            std::string& code) {
    db::SeriesRepository seriesRepo(c);
    if (sel.scope == ReportScope::Series) {
        const auto s = seriesRepo.find(sel.name.toStdString());
        if (!s)
            throw InputError("series", sel.name.toStdString(), "must be a series in the database");
        code = s->specimenCode;
        return {*s};
    }
    code = sel.name.toStdString();
    if (!db::SpecimenRepository(c).find(code))
        throw InputError("specimen", code, "must be a specimen in the database");
    return seriesRepo.forSpecimen(code);
}

// A series of 2-D airfoil frames has no specimen: the report lists the stored frames and
// plots their measured lift loops, with nothing to correlate.
ReportDocument airfoilFramesReport(db::Connection& c, const lab::TestSeries& s,
                                   const ReportSource& src, const QString& date) {
    ReportDocument doc;
    doc.title = "Correlation report: series " + q(s.name);
    doc.titleBlock = {{"Series", q(s.name)},
                      {"Kind", q(lab::toString(s.kind))},
                      {"Database", src.label},
                      {src.hashName, src.hash},
                      {"Software", QString("flutterlab %1 (git %2)").arg(kVersion, kGitHash)},
                      {"Date", date}};
    db::AirfoilRepository air(c);
    std::vector<PlotSpec> loops;
    ReportTable t{"Airfoil frames",
                  {"Frame", "Mach", "Reduced frequency", "Mean angle [deg]", "Amplitude [deg]",
                   "C_L points", "Source"},
                  {}};
    for (const auto& name : air.frameNames()) {
        const auto f = air.frame(name);
        if (!f) continue;
        t.rows.push_back({q(f->name), formatNumber(f->mach, 3),
                          formatNumber(f->reducedFrequency, 3), formatNumber(f->alphaMeanDeg, 2),
                          formatNumber(f->alphaAmplitudeDeg, 2), QString::number(f->cl.size()),
                          q(f->source)});
        MeasuredSet m{"frame " + q(f->name), {}};
        for (const auto& p : f->cl)
            m.points.push_back({units::degToRad(p.alphaDeg), p.value, !f->quasiStatic()});
        CorrelationData d;
        d.title = "Lift loop, frame " + q(f->name);
        d.measured.push_back(m);
        loops.push_back(airfoilLoopPlot("C_L", d));
    }
    doc.addSection("Measured 2-D frames")
        .paragraph("A series of 2-D airfoil frames has no specimen: there is no structural or "
                   "aeroelastic prediction "
                   "to correlate. The frames stored in the database are listed.")
        .table(t);
    auto& plots = doc.addSection("Measured lift loops");
    for (const auto& spec : loops) plots.plot(spec, spec.title + ": measured (filled: unsteady).");
    correlation::CorrelationNotes notes;
    notes.add("Series '" + s.name + "' holds 2-D airfoil frames: no correlation with a specimen");
    for (const auto& n : notes.lines()) doc.notes << q(n);
    return doc;
}

// What the sections of a specimen's report share while they are built: the specimen and its
// materials, the provenance badges of every plot, the notes, the records marked simulated
// (the title block's "Data") and each series' model options (its "Model options").
struct Composition {
    Composition(db::Connection& connection, ReportScope reportScope,
                const std::string& specimenCode, const ProgressCallback& progressCallback)
        : c(connection), scope(reportScope), code(specimenCode),
          specimen(*db::SpecimenRepository(connection).find(specimenCode)),
          lib(db::MaterialRepository(connection).library()), progress(progressCallback) {}

    db::Connection& c;
    ReportScope scope;
    std::string code;
    structure::Specimen specimen;
    laminate::MaterialLibrary lib;
    QStringList badges;
    correlation::CorrelationNotes notes;
    struct {
        int staticTests = 0, vibrationTests = 0, series = 0, calibrations = 0, runs = 0,
            allRuns = 0;
    } simulated;
    QStringList options;
    std::vector<lab::WindTunnelRun> allRuns;  // of every series reported
    ProgressCallback progress;

    void step(double fraction, const std::string& what) const {
        if (progress && !progress(fraction, what)) throw Cancelled();
    }
};

// The specimen's model with its stored K22^C, in the modes of the fit (Specimen.h): the
// torsional stiffness a stiffening wing shows over the measured twists. None without a K22^C;
// a model that cannot be built is a note.
std::optional<structure::StructuralModel> cubicModel(Composition& k) {
    if (!k.specimen.cubicTorsionStiffness) return std::nullopt;
    structure::StructuralOptions so;
    so.cubicStiffening = true;
    if (k.specimen.cubicTorsionModes) so.modes = *k.specimen.cubicTorsionModes;
    try {
        return structure::buildStructuralModel(k.specimen, k.lib, so);
    } catch (const InputError& e) {
        k.notes.add(std::string("Static stiffness with K22^C not computed: ") + e.what());
        return std::nullopt;
    }
}

void addStaticTests(ReportDocument& doc, Composition& k,
                    const structure::StructuralModel& structural) {
    std::vector<correlation::StaticCorrelation> statics;
    const auto cubic = cubicModel(k);
    for (const auto& t : db::StaticTestRepository(k.c).forSpecimen(k.code)) {
        statics.push_back(correlation::correlateStaticTest(structural, t));
        if (cubic) statics.back().withCubic = correlation::cubicTorsionStiffness(*cubic, t);
        if (t.simulated) {
            ++k.simulated.staticTests;
            k.notes.add("Simulated data: static test '" + t.label + "' is simulated, not measured");
        }
    }
    reportsections::addStaticSection(doc, statics, k.badges);
}

void addVibrationTests(ReportDocument& doc, Composition& k,
                       const structure::StructuralModel& structural) {
    std::vector<reportsections::VibrationTestRows> vib;
    for (const auto& t : db::VibrationRepository(k.c).forSpecimen(k.code)) {
        vib.push_back({q(lab::toString(t.method) + " " + t.date),
                       correlation::correlateModes(structural, t), t.modes});
        if (t.simulated) {
            ++k.simulated.vibrationTests;
            k.notes.add("Simulated data: vibration test of " + t.date +
                        " is simulated, not measured");
        }
    }
    reportsections::addVibrationSection(doc, structural, vib, k.badges);
}

// The divergence, flutter and LCO correlation of one series with runs; its progress runs
// from `f0` to `f0 + df`. Returns the model's configuration (the flutter margin's too).
aeroelastic::AeroelasticConfig addSeriesCorrelation(ReportDocument& doc, Composition& k,
                                                    const lab::TestSeries& s,
                                                    const std::vector<lab::WindTunnelRun>& runs,
                                                    double f0, double df) {
    const QString name = q(s.name);
    correlation::AeroelasticCorrelationOptions solver;
    const auto config = configFor(s, runs, k.notes, solver);
    const auto& hb = solver.boundary.hb;
    k.options << name + ": " + describe(config, cubicTorsionText(k.c, k.specimen)) +
                     QString(", harmonic balance with %1 harmonic%2 (%3)")
                         .arg(hb.harmonics)
                         .arg(hb.harmonics == 1 ? "" : "s")
                         .arg(hb.isThesis() ? "the thesis' frozen stall coefficients"
                                            : "stall coefficients evaluated in time, AFT");
    const aeroelastic::AeroelasticModel model(k.specimen, k.lib, config);
    const auto corr =
        correlation::correlateAeroelastic(model, runs, solver, [&](double f, const std::string& m) {
            k.step(f0 + df * f, s.name + ": " + m);
            return true;
        });
    for (const auto& n : corr.notConverged) k.notes.addNotConverged("series '" + s.name + "'", n);
    for (const auto& r : corr.flutter)
        if (r.farBranch)
            k.notes.add("Series '" + s.name + "': the predicted boundary at root angle " +
                        formatNumber(units::radToDeg(r.rootAngle), 2).toStdString() +
                        " deg is on the far branch");
    reportsections::addAeroelasticSections(doc, name, corr, k.badges);
    return config;
}

// A constant-root-angle series with stored time histories: its flutter margin (the modes
// identified from the responses, the damping trend and the predicted onset), computed as the
// GUI's "Damping trend" tab and `flutterlab analyze margin` compute it, with the model the
// series' correlation used (`config`: its options, and the air density of its runs), so that
// the model's first instability here is the report's flutter speed at that root angle.
void addFlutterMargin(ReportDocument& doc, Composition& k, const lab::TestSeries& s,
                      const aeroelastic::AeroelasticConfig& config, double f0) {
    if (s.kind != lab::SeriesKind::ConstantRootAngle ||
        !dampingTrendUnavailable(k.c, s.id).isEmpty())
        return;
    k.step(f0, s.name + ": flutter margin");
    try {
        const auto trend = computeMarginTrend(k.c, s.id, config);
        reportsections::addFlutterMarginSection(doc, trend, k.badges);
    } catch (const InputError& e) {
        k.notes.add("Series '" + s.name + "': flutter margin not computed: " + e.what());
    }
}

// Every series: its runs, then (a wind-tunnel series with runs) its correlation.
void addSeries(ReportDocument& doc, Composition& k, const std::vector<lab::TestSeries>& series) {
    db::RunRepository runRepo(k.c);
    for (size_t i = 0; i < series.size(); ++i) {
        const auto& s = series[i];
        const auto runs = runRepo.forSeries(s.id);
        k.allRuns.insert(k.allRuns.end(), runs.begin(), runs.end());
        reportsections::addRunsSection(doc, q(s.name), runs);
        if (s.simulated) {
            ++k.simulated.series;
            k.notes.add("Simulated data: series '" + s.name + "' is simulated, not measured");
        }
        k.notes.addSimulatedRuns(s.name, runs);
        for (const auto& r : runs) k.simulated.runs += r.simulated, ++k.simulated.allRuns;
        if (s.kind == lab::SeriesKind::AirfoilFrames) continue;
        if (runs.empty()) {
            k.notes.add("Series '" + s.name + "' has no runs: nothing to correlate");
            continue;
        }
        const double f0 = 0.1 + 0.85 * i / series.size(), df = 0.85 / series.size();
        const auto config = addSeriesCorrelation(doc, k, s, runs, f0, 0.9 * df);
        addFlutterMargin(doc, k, s, config, f0 + 0.9 * df);
    }
    if (series.empty())
        k.notes.add("Specimen " + k.code + " has no test series: no wind-tunnel data to correlate");
}

// The specimen's calibration versions (specimen scope), or those the reported runs used.
void addCalibrations(ReportDocument& doc, Composition& k) {
    std::vector<lab::Calibration> cals;
    db::CalibrationRepository calRepo(k.c);
    if (k.scope == ReportScope::Specimen) {
        cals = calRepo.forSpecimen(k.code);
    } else {
        std::set<std::int64_t> ids;
        for (const auto& r : k.allRuns) {
            if (r.bendingCalibrationId) ids.insert(r.bendingCalibrationId);
            if (r.torsionCalibrationId) ids.insert(r.torsionCalibrationId);
        }
        for (auto id : ids)
            if (auto cal = calRepo.find(id)) cals.push_back(*cal);
    }
    for (const auto& cal : cals)
        if (cal.simulated) {
            ++k.simulated.calibrations;
            k.notes.add("Simulated data: calibration version " + std::to_string(cal.id) + " (" +
                        lab::toString(cal.channel) + ") is simulated, not measured");
        }
    // The output unit of each version is that of the static test it was fitted to.
    std::map<std::int64_t, QString> units;
    db::StaticTestRepository tests(k.c);
    for (const auto& cal : cals)
        if (cal.staticTestId)
            if (const auto t = tests.find(cal.staticTestId))
                units[cal.id] = QString::fromStdString(lab::toString(t->outputUnit));
    reportsections::addCalibrationSection(doc, cals, k.allRuns, calRepo.forSpecimen(k.code), units);
}

// The title block's "Data" (what is simulated) and "Model options", before its date.
void addDataAndModelOptions(ReportDocument& doc, const Composition& k) {
    QStringList sim;
    auto count = [&](int n, const char* one, const char* many) {
        if (n > 0) sim << QString("%1 %2").arg(n).arg(n == 1 ? one : many);
    };
    count(k.simulated.staticTests, "static test", "static tests");
    count(k.simulated.vibrationTests, "vibration test", "vibration tests");
    count(k.simulated.series, "series", "series");
    count(k.simulated.calibrations, "calibration version", "calibration versions");
    if (k.simulated.runs > 0)
        sim << QString("%1 of %2 runs").arg(k.simulated.runs).arg(k.simulated.allRuns);
    doc.titleBlock.insert(
        doc.titleBlock.end() - 1,
        {"Data", sim.isEmpty() ? QString("measured (no record is marked simulated)")
                               : "SIMULATED (simulated rig, not measured): " + sim.join(", ")});
    doc.titleBlock.insert(
        doc.titleBlock.end() - 1,
        {"Model options", "structure: 5 Ritz modes, linear statics and free vibration" +
                              (k.options.isEmpty() ? QString() : "; " + k.options.join("; "))});
}

}  // namespace

ReportDocument composeReport(db::Database& database, const ReportSelection& sel,
                             const ReportContext& ctx, const ProgressCallback& progress) {
    if (ctx.date.isEmpty())
        throw InputError("report date", "", "must be given (the report never reads the clock)");
    auto& c = database.connection();
    std::string code;
    const auto series = selectedSeries(c, sel, code);
    const bool server = c.backend() == db::Backend::Postgres;
    ReportSource src;
    src.label = !ctx.databaseLabel.isEmpty() ? ctx.databaseLabel
                : server                     ? q(db::describe(database).summary())
                                             : q(database.path());
    src.hashName = server ? "Records SHA-256" : "Database SHA-256";
    src.hash = !ctx.databaseSha256.isEmpty() ? ctx.databaseSha256
               : server                      ? q(db::recordsHash(c))
                                             : sha256OfFile(q(database.path()));
    if (code.empty()) return airfoilFramesReport(c, series.front(), src, ctx.date);

    Composition k(c, sel.scope, code, progress);
    ReportDocument doc;
    doc.title = sel.scope == ReportScope::Series ? "Correlation report: series " + sel.name
                                                 : "Correlation report: " + q(code);
    titleBlock(doc, k.specimen, k.lib, src, ctx.date);
    k.notes.addMaterials(k.specimen, k.lib);
    k.badges = provenanceBadges(k.specimen, k.lib);  // on every plot

    // Structure: 5 Ritz modes, linear (model.md §4-5).
    k.step(0.02, "structural model");
    structure::StructuralOptions so;
    const auto structural = structure::buildStructuralModel(k.specimen, k.lib, so);
    for (const auto& w : structural.warnings) k.notes.add("Structural model: " + w);
    // Simulated records (their `simulated` fields, schema 3): notes and the title block.
    addStaticTests(doc, k, structural);
    addVibrationTests(doc, k, structural);
    addSeries(doc, k, series);
    addCalibrations(doc, k);
    addDataAndModelOptions(doc, k);
    for (const auto& n : k.notes.lines()) doc.notes << q(n);
    k.step(1.0, "composed");
    return doc;
}

QString sha256OfFile(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    QCryptographicHash h(QCryptographicHash::Sha256);
    if (!h.addData(&f)) return {};
    return QString::fromLatin1(h.result().toHex());
}

}  // namespace flutter::ui
