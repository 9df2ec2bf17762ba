#include "db/VibrationCsv.h"

#include "core/common/Error.h"
#include "core/io/Csv.h"
#include "core/lab/LabRecords.h"
#include "db/VibrationRepository.h"

namespace flutter::db {

std::vector<std::string> vibrationCsvHeader() {
    return {"specimen", "date", "method", "mode", "frequency_hz", "damping_ratio", "notes"};
}

std::vector<std::int64_t> importVibrationCsv(Connection& c, const std::string& text,
                                             const std::string& src) {
    const auto t = csv::parse(text);
    const std::string pre = src.empty() ? "" : src + " ";
    std::vector<int> col;
    for (const auto& h : vibrationCsvHeader()) {
        const int k = t.column(h);
        if (k < 0 && h != "damping_ratio" && h != "notes")
            throw InputError(pre + "header", h,
                             "column is required (" + csv::joinRow(vibrationCsvHeader()) + ")");
        col.push_back(k);
    }
    std::vector<lab::VibrationTest> tests;
    for (size_t i = 0; i < t.rows.size(); ++i) {
        const auto& r = t.rows[i];
        const std::string line = pre + "line " + std::to_string(t.rowLines[i]) + " ";
        auto get = [&](int k) -> std::string {
            return col[k] >= 0 && col[k] < int(r.size()) ? r[col[k]] : "";
        };
        const std::string spec = get(0), date = get(1);
        const auto method = lab::vibrationMethodFromString(get(2), line + "method");
        if (tests.empty() || tests.back().specimenCode != spec || tests.back().date != date ||
            tests.back().method != method) {
            lab::VibrationTest v;
            v.specimenCode = spec;
            v.date = date;
            v.method = method;
            v.notes = get(6);
            tests.push_back(v);
        }
        lab::VibrationMode m;
        m.label = get(3);
        m.frequency = csv::toDouble(get(4), line + "frequency_hz");
        if (!get(5).empty()) m.dampingRatio = csv::toDouble(get(5), line + "damping_ratio");
        tests.back().modes.push_back(m);
    }
    if (tests.empty()) throw InputError(pre + "rows", "0", "at least one mode row is required");
    for (const auto& v : tests) v.validate();
    VibrationRepository repo(c);
    Transaction tx(c);
    std::vector<std::int64_t> ids;
    for (const auto& v : tests) ids.push_back(repo.insert(v));
    tx.commit();
    return ids;
}

}  // namespace flutter::db
