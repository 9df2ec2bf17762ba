#include "db/DemoDatabase.h"

#include "core/aero/AirfoilFrame.h"
#include "core/common/Units.h"
#include "core/lab/LabRecords.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"
#include "db/AirfoilRepository.h"
#include "db/Database.h"
#include "db/MaterialRepository.h"
#include "db/RepoSupport.h"
#include "db/SeriesMargin.h"
#include "db/SeriesRepository.h"
#include "db/SimulatedCampaign.h"
#include "db/SpecimenRepository.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

namespace flutter::db {

namespace {
bool isDir(const std::string& p) {
    struct stat st {};
    return !p.empty() && ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}
std::vector<std::string> frameFiles(const std::string& dir) {
    std::vector<std::string> v;
    if (DIR* d = ::opendir(dir.c_str())) {
        while (dirent* e = ::readdir(d)) {
            std::string n = e->d_name;
            if (n.rfind("frame_", 0) == 0 && n.size() > 10 && n.substr(n.size() - 4) == ".csv")
                v.push_back(dir + "/" + n);
        }
        ::closedir(d);
    }
    std::sort(v.begin(), v.end());
    return v;
}
void removeDb(const std::string& p) {
    for (const char* ext : {"", "-wal", "-shm", "-journal"}) std::remove((p + ext).c_str());
}
void mkdirs(const std::string& dir) {
    for (size_t i = 1; i <= dir.size(); ++i)
        if (i == dir.size() || dir[i] == '/') ::mkdir(dir.substr(0, i).c_str(), 0755);
}
}  // namespace

SeriesRigOptions demoCampaignSeries() {
    SeriesRigOptions o;
    o.rootAngleRad = units::degToRad(2.0);
    // Through flutter: steady to 34.5 m/s, oscillating at 35.5 and 36, the simulated wing
    // diverges at 37 (that run is stored aborted and the series stops there). The rig's onset
    // (34.88 m/s) lies inside the 1 m/s bracket and the oscillating runs 0.6 and 1.1 m/s above
    // it: there the cycle is settled and large enough to compare (docs/calibration.md §9).
    o.velocities = {20, 24, 28, 32, 34.5, 35.5, 36, 37, 38};
    o.durationS = 0.6;
    o.sampleRateHz = 250;
    // Settled records: at 35.5 and 36 m/s the record's frequency and tip-twist amplitude are the
    // same to 4 digits after 1, 2, 3, 4 or 6 s of settling; 4 s keeps a margin. (At 35 m/s, 0.12
    // m/s above the onset, the amplitude is 0.50, 0.48, 0.47 deg after 1, 2, 4 s; the stalled
    // cycle at 36.5 m/s is not harmonic and its zero-crossing frequency wanders by 2 Hz.)
    o.settleS = 4.0;
    // The model's default Gauss rule (model.md §6), which the GUI and the report predict with:
    // with 6 points the flutter onset at 2 deg moves by 0.4 m/s (34.50 against 34.88 m/s).
    o.gaussPoints = 12;
    o.stepsPerSecond = 5000;  // ~100 RK4 steps per period of the 49 Hz torsion mode
    // Predicted like for like with the rig: cubic stiffening with the K22^C fitted to the
    // campaign's static tests (stored with the specimen by simulateCampaign), and the limit
    // cycles by harmonic balance with 3 harmonics and the ONERA stall coefficients evaluated in
    // time (the rig's time marching's rule): at 36 m/s the thesis' one harmonic is 17% short of
    // the marched cycle even with the rig's own K22^C, three harmonics 1%.
    o.modelOptionsJson = R"({"cubic_stiffening":true,"harmonics":3,"hb":"aft","modes":2})";
    return o;
}

SeriesRigOptions demoTurbulenceSeries() {
    SeriesRigOptions o = demoCampaignSeries();
    o.name = std::string("SIMULATED ") + kDemoCampaignSpecimen + " turbulence root angle 2 deg";
    // 0.93 to 0.995 of the rig's onset (34.88 m/s): the torsion-like mode's damping stays near
    // 0.073 up to 33 m/s and falls steeply above (hard flutter), so only runs this close to the
    // onset point at it.
    o.velocities = {32.5, 33.25, 34.0, 34.4, 34.7};
    o.durationS = 20;
    o.sampleRateHz = 250;
    o.settleS = 1.0;
    o.stepsPerSecond = 2000;  // 41 RK4 steps per period of the 49 Hz torsion mode
    calibration::TurbulenceOptions t;
    t.rmsAngleRad = units::degToRad(0.1);
    t.minFrequencyHz = 2;
    t.maxFrequencyHz = 100;
    o.turbulence = t;
    // The gust shakes the wing by up to 0.01 V on the torsion bridge near the onset, more than
    // the 20 noise SDs (0.004 V) that mark an oscillating run of the undisturbed series: here
    // an oscillation counts as flutter above 0.04 V, a quarter of the limit cycle's 0.16 V at
    // 35.5 m/s.
    o.amplitudeThresholdV = 0.04;
    o.seed = 17;
    return o;
}

void buildDemoDatabase(const std::string& path, const std::string& framesDir,
                       std::vector<std::string>* notes) {
    auto note = [&](const std::string& s) {
        if (notes) notes->push_back(s);
    };
    if (auto slash = path.find_last_of('/'); slash != std::string::npos && slash > 0)
        mkdirs(path.substr(0, slash));
    const std::string tmp = path + ".building-" + std::to_string(::getpid());
    removeDb(tmp);
    try {
        {
            const ScopedWriteTime at(kDemoWriteTime);  // reproducible bytes (RepoSupport.h)
            Database db(tmp);
            Connection& c = db.connection();
            c.setAuthor(kDemoAuthor);
            Transaction tx(c);
            const auto& lib = laminate::MaterialLibrary::bundled();
            MaterialRepository mr(c);
            for (const auto& m : lib.plies) mr.insert(m);
            for (const auto& m : lib.isotropic) mr.insert(m);
            SpecimenRepository sr(c);
            for (const auto& s : structure::bundledSpecimens()) sr.insert(s);
            note(std::to_string(lib.plies.size() + lib.isotropic.size()) + " materials and " +
                 std::to_string(structure::bundledSpecimens().size()) +
                 " specimens from the bundled data");
            {
                // One SIMULATED campaign made by the simulated rig (never data): static tests,
                // calibration, vibration test and a constant-root-angle series through flutter.
                const auto k = simulateCampaign(c, kDemoCampaignSpecimen, demoCampaignSeries(),
                                                kDemoCoupleTests);
                int unsteady = 0;
                for (const auto& r : k.series.reduced) unsteady += r.run.flutterObserved ? 1 : 0;
                note("SIMULATED campaign for " + std::string(kDemoCampaignSpecimen) +
                     " (simulated rig, never data): " +
                     std::to_string(k.calibration.points.points.size()) +
                     " static points, calibration versions " +
                     std::to_string(k.calibration.bending.id) + "/" +
                     std::to_string(k.calibration.torsion.id) + ", " +
                     (k.k22c.stored
                          ? "K22^C " + k.k22c.stored->provenance() + " (stored with the specimen)"
                          : "K22^C " + k.k22c.note) +
                     ", a vibration test, " + std::to_string(k.series.runIds.size()) + " runs (" +
                     std::to_string(unsteady) + " unsteady) from " + k.series.responseModel);
                const auto t = simulateSeries(c, kDemoCampaignSpecimen, demoTurbulenceSeries());
                note("SIMULATED turbulence-driven series for " +
                     std::string(kDemoCampaignSpecimen) +
                     " (simulated rig, never data): " + std::to_string(t.runIds.size()) +
                     " runs below the onset from " + t.responseModel);
                // Their identified modes, stored with them as `analyze margin --store` stores
                // them (bands from the series' model: 2 modes, the fitted K22^C).
                aeroelastic::AeroelasticConfig cfg;
                cfg.modes = 2;
                cfg.cubicStiffening = true;
                SeriesMarginOptions mo;
                mo.store = true;
                mo.useStored = false;
                const auto m = analyzeSeriesMargin(c, t.seriesId, cfg, mo);
                note("identified modes stored with " + std::to_string(m.runs.size()) +
                     " runs of the turbulence-driven series");
            }
            if (isDir(framesDir)) {
                lab::TestSeries s;
                s.name = "McAlister frames";
                s.kind = lab::SeriesKind::AirfoilFrames;
                s.tunnel = "NASA Ames 7x10 ft";
                s.notes = "NASA TM-84245 dynamic-stall frames (NACA 0012), read from " + framesDir;
                const std::int64_t sid = SeriesRepository(c).insert(s);
                AirfoilRepository ar(c);
                int n = 0;
                for (const auto& f : frameFiles(framesDir)) {
                    ar.insertFrame(aero::readAirfoilFrame(f), sid);
                    ++n;
                }
                note(std::to_string(n) + " McAlister frames from " + framesDir);
            } else {
                note("frames folder '" + framesDir +
                     "' not found: the McAlister frame series was left out");
            }
            tx.commit();
            c.exec("PRAGMA wal_checkpoint(TRUNCATE)");
        }
        if (std::rename(tmp.c_str(), path.c_str()) != 0)
            throw DbError("cannot move the demo database into place at '" + path + "'");
        for (const char* ext : {"-wal", "-shm"}) std::remove((path + ext).c_str());
        removeDb(tmp);
    } catch (...) {
        removeDb(tmp);
        throw;
    }
}

std::string defaultDemoDatabasePath() {
    if (const char* p = std::getenv("FLUTTERLAB_DEMO_DB"); p && *p) return p;
    if (const char* x = std::getenv("XDG_DATA_HOME"); x && *x)
        return std::string(x) + "/FlutterLab/demo.flab";
    const char* home = std::getenv("HOME");
    return std::string(home && *home ? home : ".") + "/.local/share/FlutterLab/demo.flab";
}

std::string defaultFramesDir(const std::string& sourceDir) {
    if (const char* p = std::getenv("FLUTTERLAB_FRAMES_DIR"); p && *p) return p;
    if (!sourceDir.empty()) return sourceDir + "/../shared/data/mcalister";
    return "";
}

}  // namespace flutter::db
