#include "db/VibrationCsv.h"

#include "core/common/Error.h"
#include "core/io/Csv.h"
#include "core/lab/LabRecords.h"
#include "db/VibrationRepository.h"

#include <algorithm>
#include <fstream>

namespace flutter::db {

std::vector<std::string> vibrationCsvHeader() {
    return {"specimen", "date", "method", "mode", "frequency_hz", "damping_ratio", "notes"};
}

namespace {

// The column of each header name, refusing unknown and repeated columns and missing required ones.
std::vector<int> vibrationColumns(const std::vector<std::string>& header, const std::string& pre) {
    const auto known = vibrationCsvHeader();
    for (size_t i = 0; i < header.size(); ++i) {
        if (std::find(known.begin(), known.end(), header[i]) == known.end())
            throw InputError(pre + "header", header[i],
                             "is not a known column (" + csv::joinRow(known) + ")");
        if (std::find(header.begin(), header.begin() + long(i), header[i]) !=
            header.begin() + long(i))
            throw InputError(pre + "header", header[i], "appears twice");
    }
    std::vector<int> col;
    for (const auto& h : known) {
        const auto it = std::find(header.begin(), header.end(), h);
        const int k = it == header.end() ? -1 : int(it - header.begin());
        if (k < 0 && h != "damping_ratio" && h != "notes")
            throw InputError(pre + "header", h, "column is required (" + csv::joinRow(known) + ")");
        col.push_back(k);
    }
    return col;
}

}  // namespace

std::vector<std::int64_t> importVibrationCsv(Connection& c, csv::Reader& in,
                                             const std::string& src) {
    const std::string pre = src.empty() ? "" : src + " ";
    const std::string source = src.empty() ? "vibration CSV" : src;
    std::vector<std::string> header, r;
    if (!in.next(header)) csv::throwNoDataRows(source, false);
    const std::vector<int> col = vibrationColumns(header, pre);
    std::vector<lab::VibrationTest> tests;  // a few modes each
    while (in.next(r)) {
        const std::string line = pre + "line " + std::to_string(in.line()) + " ";
        if (r.size() != header.size())
            throw InputError(line + "fields", std::to_string(r.size()),
                             "must equal the header's " + std::to_string(header.size()));
        auto get = [&](int k) -> std::string { return col[k] >= 0 ? r[col[k]] : ""; };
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
    if (tests.empty()) csv::throwNoDataRows(source, true);
    for (const auto& v : tests) v.validate();
    VibrationRepository repo(c);
    Transaction tx(c);
    std::vector<std::int64_t> ids;
    for (const auto& v : tests) ids.push_back(repo.insert(v));
    tx.commit();
    return ids;
}

std::vector<std::int64_t> importVibrationCsv(Connection& c, const std::string& text,
                                             const std::string& src) {
    csv::Reader in{std::string_view(text)};
    return importVibrationCsv(c, in, src);
}

std::vector<std::int64_t> importVibrationCsvFile(Connection& c, const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError("CSV file", path, "cannot be opened");
    csv::Reader in(f);
    return importVibrationCsv(c, in, path);
}

}  // namespace flutter::db
