#include "ui/support/SampleSnapshot.h"

namespace flutter::ui::test {

ProjectSnapshot sampleSnapshot() {
    ProjectSnapshot s;
    s.databasePath = "/tmp/flutterlab-test/demo.flab";
    s.materials.push_back({1, "AS4/3501-6 graphite/epoxy", "", {{"E1", "98.0 GPa"}}});
    s.materials.push_back({2, "Styrofoam HD-300", "assumed", {{"Density", "46 kg/m³"}}});
    SpecimenItem sp;
    sp.id = 10;
    sp.label = "SP-01 [0_2/90]_s";
    sp.properties = {{"Layup", "[0_2/90]_s"}, {"Span", "305 mm"}};
    sp.staticTests.push_back({20, "Tip load 2026-11-02", "", {}});
    sp.calibrations.push_back({30, "Balance v3", "", {}});
    sp.vibrationTests.push_back({40, "Tap test 2026-11-03", "", {}});
    TestSeriesItem ts;
    ts.id = 50;
    ts.label = "Flutter sweep A";
    ts.runs = {{60, "Run 1: 18 m/s, 2°", "", {}},
               {61, "Run 2: 20 m/s, 2°", "", {}},
               {62, "Run 3: 22 m/s, 2°", "simulated", {}}};
    sp.testSeries.push_back(ts);
    s.specimens.push_back(sp);
    s.airfoilFrames.push_back({70, "NACA 0012 frame 10022", "", {}});
    return s;
}

}  // namespace flutter::ui::test
