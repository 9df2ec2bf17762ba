#include "ui/support/SampleReport.h"

#include "ui/report/Comparison.h"
#include "ui/support/SamplePlots.h"

#include <optional>

namespace flutter::ui::test {

ReportDocument sampleReport() {
    ReportDocument doc;
    doc.title = "Correlation report: " + kNastySpecimen;
    doc.titleBlock = {{"Specimen", kNastySpecimen},
                      {"Layup", "[0_2/90]_s"},
                      {"Material", "Styrofoam HD-300 (assumed)"},
                      {"Date", "2026-12-14"}};
    auto& s = doc.addSection("Natural frequencies");
    s.paragraph("Free vibration of the cantilevered plate, predicted against measured.");
    ReportTable freq;
    freq.caption = "Natural frequencies";
    freq.headers = comparisonHeaders("Mode", "Hz");
    freq.rows.push_back(comparisonRow("1st bending", 8.74, 8.5, 2));
    freq.rows.push_back(comparisonRow("1st torsion", 50.1, 48.2, 2));
    freq.rows.push_back(comparisonRow("2nd bending", std::nullopt, 63.0, 2));
    s.table(freq);
    auto& f = doc.addSection("Flutter");
    ReportTable flutter;
    flutter.caption = "Flutter speed per root angle";
    flutter.headers = comparisonHeaders("Root angle", "m/s");
    flutter.rows.push_back(comparisonRow("0 deg", 26.0, 27.0, 1));
    flutter.rows.push_back(comparisonRow("4 deg", 25.1, 0.0, 1));
    f.table(flutter);
    PlotSpec plot = sampleLoadDeflection();
    plot.badges << "specimen " + kNastySpecimen;
    f.plot(plot, "Static load–deflection, " + kNastySpecimen);
    doc.notes << "assumed material: Styrofoam HD-300"
              << "2nd bending: eigen-analysis did not converge";
    return doc;
}

ReportDocument emptySeriesReport() {
    ReportDocument doc;
    doc.title = "Correlation report: series S-empty";
    auto& s = doc.addSection("Test series S-empty");
    s.paragraph("This series has no runs.");
    ReportTable t;
    t.caption = "Flutter speed per root angle";
    t.headers = comparisonHeaders("Root angle", "m/s");
    t.emptyText = "No runs in this series.";
    s.table(t);
    PlotSpec empty;
    empty.title = "Flutter boundary";
    empty.x = {"Root angle of attack", "deg"};
    empty.y = {"Flutter velocity", "m/s"};
    empty.emptyText = "No runs in this series.";
    s.plot(empty);
    return doc;
}

}  // namespace flutter::ui::test
