// Report rendering (ui/report): a synthetic ReportDocument (tests/ui/support/SamplePlots.cpp:
// one plot of every kind, 13 plots, plus a 120-row comparison table — synthetic numbers, not
// data) to PDF and to self-contained HTML, and the small sample report of the renderer tests.
// Needs the QApplication of BenchMain.cpp and QT_QPA_PLATFORM=offscreen (scripts/bench sets it).
#ifdef FLUTTERLAB_BENCH_UI
#include "ui/report/Comparison.h"
#include "ui/report/ReportHtml.h"
#include "ui/report/ReportPdf.h"
#include "ui/support/SamplePlots.h"
#include "ui/support/SampleReport.h"

#include <benchmark/benchmark.h>

using namespace flutter::ui;

namespace {
ReportDocument fullReport() {
    ReportDocument doc;
    doc.title = "Benchmark report (synthetic)";
    doc.titleBlock = {{"Specimen", "P-0290"}, {"Date", "2026-12-14"}};
    auto& plots = doc.addSection("Every plot kind");
    const auto kinds = test::samplePlotKinds();
    for (const auto& [name, spec] : kinds) plots.plot(spec, name);
    ReportTable t;
    t.caption = "Tip twist per run";
    t.headers = comparisonHeaders("Run", "deg");
    for (int i = 0; i < 120; ++i)
        t.rows.push_back(
            comparisonRow(QString("run %1").arg(i), 1.0 + 0.01 * i, 1.02 + 0.01 * i, 2));
    doc.addSection("Runs").paragraph("Synthetic numbers for the benchmark.").table(t);
    doc.notes << "Synthetic document: not measured data.";
    return doc;
}
}  // namespace

static void BM_ReportPdfFull(benchmark::State& s) {
    const ReportDocument doc = fullReport();
    qint64 bytes = 0;
    for (auto _ : s) bytes = renderReportPdf(doc).size();
    s.counters["plots"] = double(doc.plots().size());
    s.counters["pdf_kib"] = double(bytes) / 1024;
}
BENCHMARK(BM_ReportPdfFull)->Unit(benchmark::kMillisecond);

static void BM_ReportHtmlFull(benchmark::State& s) {
    const ReportDocument doc = fullReport();
    qint64 bytes = 0;
    for (auto _ : s) bytes = renderReportHtml(doc).size();
    s.counters["html_kib"] = double(bytes) / 1024;
}
BENCHMARK(BM_ReportHtmlFull)->Unit(benchmark::kMillisecond);

static void BM_ReportPdfSample(benchmark::State& s) {
    const ReportDocument doc = test::sampleReport();
    for (auto _ : s) benchmark::DoNotOptimize(renderReportPdf(doc).size());
}
BENCHMARK(BM_ReportPdfSample)->Unit(benchmark::kMillisecond);
#endif
