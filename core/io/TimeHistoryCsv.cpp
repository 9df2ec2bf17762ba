#include "core/io/TimeHistoryCsv.h"

#include "core/io/NumberText.h"

#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/io/Csv.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <sstream>

namespace flutter::signal {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

bool isNumber(const std::string& s) {
    try {
        csv::toDouble(s, "");
        return true;
    } catch (const InputError&) {
        return false;
    }
}

// Neither blank nor a comment/settings line.
bool isDataLine(const std::string& line) {
    const std::string t = csv::trim(line);
    return !t.empty() && t[0] != '#';
}

bool isTimeName(const std::string& n) {
    const std::string l = lower(n);
    return l == "time" || l == "t" || l == "time_s" || l == "time_ms";
}

}  // namespace

struct TimeHistoryCsvReader::Impl {
    std::unique_ptr<std::istream> in;
    std::string source;
    TimeHistoryCsvOptions opt;
    std::uint64_t totalBytes = 0, bytesRead = 0;
    TimeHistory header;
    int lineNo = 0;
    int columns = 0;
    int timeCol = -1;
    std::vector<int> channelCols;
    double timeScale = 1.0;
    bool rateStated = false;
    double dt = 0, t0 = 0;
    std::size_t frames = 0;
    std::deque<std::pair<int, std::string>> pending;
    // Online least squares of t against the row index (Welford).
    double meanI = 0, meanT = 0, cIT = 0, m2I = 0;

    std::string where(int line) const { return source + " line " + std::to_string(line); }

    bool rawLine(std::pair<int, std::string>& out) {
        std::string s;
        if (!std::getline(*in, s)) return false;
        bytesRead += s.size() + 1;
        if (lineNo == 0 && s.rfind("\xEF\xBB\xBF", 0) == 0) s.erase(0, 3);  // UTF-8 BOM
        if (!s.empty() && s.back() == '\r') s.pop_back();
        out = {++lineNo, s};
        return true;
    }
    // Next non-blank, non-comment line (from the peeked queue first).
    bool dataLine(std::pair<int, std::string>& out) {
        if (!pending.empty()) {
            out = pending.front();
            pending.pop_front();
            return true;
        }
        while (rawLine(out))
            if (isDataLine(out.second)) return true;
        return false;
    }
    bool peekDataLine(std::size_t k, std::pair<int, std::string>& out) {
        std::pair<int, std::string> l;
        while (pending.size() <= k) {
            bool got = false;
            while (rawLine(l))
                if (isDataLine(l.second)) {
                    got = true;
                    break;
                }
            if (!got) return false;
            pending.push_back(l);
        }
        out = pending[k];
        return true;
    }

    void readHeader();
    // The steps of readHeader, in order.
    void readSetting(int line, const std::string& comment,
                     std::map<std::string, std::string>& unitOf);
    void nameBareColumns(const std::pair<int, std::string>& l, std::vector<std::string>& names);
    void checkNamedChannels(const std::pair<int, std::string>& l,
                            const std::vector<std::string>& names) const;
    void assignColumns(const std::pair<int, std::string>& l, const std::vector<std::string>& names,
                       const std::map<std::string, std::string>& unitOf);
    void setTimeScale(const std::vector<std::string>& names,
                      const std::map<std::string, std::string>& unitOf);
    void setSampling();
    std::vector<double> parseRow(const std::pair<int, std::string>& l) const;
};

// A "# key: value" (or "# key = value") settings line; any other comment is a free note.
void TimeHistoryCsvReader::Impl::readSetting(int line, const std::string& c,
                                             std::map<std::string, std::string>& unitOf) {
    const size_t sep = c.find_first_of(":=");
    const std::string key = sep == std::string::npos ? "" : lower(csv::trim(c.substr(0, sep)));
    const std::string val = sep == std::string::npos ? "" : csv::trim(c.substr(sep + 1));
    if (key == "sample_rate_hz" || key == "sample_rate") {
        header.sampleRateHz = csv::toDouble(val, where(line) + " sample_rate_hz");
        requirePositive(where(line) + " sample_rate_hz", header.sampleRateHz);
        rateStated = true;
    } else if (key == "start_time_s") {
        header.startTimeS = csv::toDouble(val, where(line) + " start_time_s");
    } else if (key == "simulated") {
        const std::string v = lower(val);
        if (v != "true" && v != "false")
            throw InputError(where(line) + " simulated", val, "must be true or false");
        header.simulated = v == "true";
    } else if (key == "units") {
        for (const std::string& pair : csv::splitLine(val, where(line) + " units")) {
            const size_t eq = pair.find('=');
            if (eq == std::string::npos)
                throw InputError(where(line) + " units", pair, "must be written name=unit");
            unitOf[csv::trim(pair.substr(0, eq))] = csv::trim(pair.substr(eq + 1));
        }
    } else {
        header.notes.push_back(c);
    }
}

// A bare file's first row holds numbers: the first column is the time, the others are named by
// the options (two columns: "signal"; more: channel1, channel2, ...).
void TimeHistoryCsvReader::Impl::nameBareColumns(const std::pair<int, std::string>& l,
                                                 std::vector<std::string>& names) {
    if (columns < 2)
        throw InputError(where(l.first), l.second,
                         "a bare file needs a time column and at least one value column");
    timeCol = 0;
    std::vector<std::string> ch = opt.bareChannelNames;
    if (ch.empty()) {
        if (columns == 2)
            ch = {"signal"};
        else
            for (int i = 1; i < columns; ++i) ch.push_back("channel" + std::to_string(i));
    }
    if (static_cast<int>(ch.size()) != columns - 1)
        throw InputError(where(l.first), InputError::str(columns) + " columns",
                         "bare file needs time plus " + InputError::str(ch.size()) +
                             " value columns");
    names = {"time"};
    names.insert(names.end(), ch.begin(), ch.end());
}

// A file with a header row names its channels; names given for a bare file must agree with it.
void TimeHistoryCsvReader::Impl::checkNamedChannels(const std::pair<int, std::string>& l,
                                                    const std::vector<std::string>& names) const {
    if (opt.bareChannelNames.empty()) return;
    std::vector<std::string> values;
    for (const auto& n : names)
        if (!isTimeName(n)) values.push_back(n);
    if (values != opt.bareChannelNames)
        throw InputError("channel names", csv::joinRow(opt.bareChannelNames),
                         "contradict the header row of " + source + " line " +
                             std::to_string(l.first) + " (" + csv::joinRow(values) +
                             "); channel names are for a bare file (no header row)");
}

// The time column (at most one) and the value channels with their units.
void TimeHistoryCsvReader::Impl::assignColumns(const std::pair<int, std::string>& l,
                                               const std::vector<std::string>& names,
                                               const std::map<std::string, std::string>& unitOf) {
    for (int i = 0; i < columns; ++i) {
        if (names[i].empty())
            throw InputError(where(l.first) + " column " + std::to_string(i + 1), "",
                             "needs a name");
        if (isTimeName(names[i])) {
            if (timeCol >= 0 && timeCol != i)
                throw InputError(where(l.first), names[i], "only one time column allowed");
            timeCol = i;
        }
    }
    for (int i = 0; i < columns; ++i) {
        if (i == timeCol) continue;
        for (int j : channelCols)
            if (names[j] == names[i])
                throw InputError(where(l.first), names[i], "column names must be unique");
        channelCols.push_back(i);
        Channel c;
        c.name = names[i];
        const auto u = unitOf.find(names[i]);
        c.unit = u != unitOf.end() ? u->second : "";
        header.channels.push_back(c);
    }
    if (channelCols.empty())
        throw InputError(where(l.first), l.second, "needs at least one value column");
}

// Times in s, or in ms (the units setting, or a column called time_ms) scaled to s.
void TimeHistoryCsvReader::Impl::setTimeScale(const std::vector<std::string>& names,
                                              const std::map<std::string, std::string>& unitOf) {
    if (timeCol < 0) return;
    const auto u = unitOf.find(names[timeCol]);
    const std::string tu =
        u != unitOf.end() ? u->second : (lower(names[timeCol]) == "time_ms" ? "ms" : "s");
    if (tu == "ms")
        timeScale = units::msToS(1.0);
    else if (tu != "s")
        throw InputError(source + " time unit", tu, "must be s or ms");
}

// The sampling step: 1/rate when the rate is stated (options first, then the file), else the
// first step of the time column; the start time from the first row.
void TimeHistoryCsvReader::Impl::setSampling() {
    if (opt.sampleRateHz > 0) {
        header.sampleRateHz = opt.sampleRateHz;
        rateStated = true;
    }
    if (timeCol < 0) {
        if (!rateStated)
            throw InputError(source + " sample_rate_hz", "not stated",
                             "is required when there is no time column");
        dt = 1.0 / header.sampleRateHz;
        return;
    }
    std::pair<int, std::string> r0, r1;
    if (!peekDataLine(0, r0)) return;  // no data: readChunk returns 0, the importer reports it
    t0 = parseRow(r0)[timeCol];
    header.startTimeS = t0;
    if (rateStated) {
        dt = 1.0 / header.sampleRateHz;
        return;
    }
    if (!peekDataLine(1, r1))
        throw InputError(source, "one row",
                         "needs at least two rows to infer the sample rate from the time column");
    dt = parseRow(r1)[timeCol] - t0;
    if (!(dt > 0))
        throw InputError(where(r1.first) + " time", InputError::str(t0 + dt),
                         "must increase from the previous row");
    header.sampleRateHz = 1.0 / dt;
}

// Settings and notes up to the header row (or a bare file's first data row), then the columns
// and the sampling.
void TimeHistoryCsvReader::Impl::readHeader() {
    std::map<std::string, std::string> unitOf;
    std::pair<int, std::string> l;
    std::vector<std::string> names;
    bool bare = false;
    for (;;) {
        if (!rawLine(l)) csv::throwNoDataRows(source, false);
        const std::string t = csv::trim(l.second);
        if (t.empty()) continue;
        if (t[0] == '#') {
            readSetting(l.first, csv::trim(t.substr(1)), unitOf);
            continue;
        }
        names = csv::splitLine(t, where(l.first));
        if (isNumber(names[0])) {
            bare = true;
            pending.push_back(l);
        }
        break;
    }
    columns = static_cast<int>(names.size());
    if (bare)
        nameBareColumns(l, names);
    else
        checkNamedChannels(l, names);
    assignColumns(l, names, unitOf);
    setTimeScale(names, unitOf);
    setSampling();
}

std::vector<double>
TimeHistoryCsvReader::Impl::parseRow(const std::pair<int, std::string>& l) const {
    const std::vector<std::string> f = csv::splitLine(l.second, where(l.first));
    if (static_cast<int>(f.size()) != columns)
        throw InputError(where(l.first), l.second,
                         "has " + std::to_string(f.size()) + " fields, expected " +
                             std::to_string(columns));
    std::vector<double> v(columns);
    for (int i = 0; i < columns; ++i) {
        const std::string name =
            i == timeCol ? "time"
                         : header
                               .channels[std::find(channelCols.begin(), channelCols.end(), i) -
                                         channelCols.begin()]
                               .name;
        v[i] = csv::toDouble(f[i], where(l.first) + " column " + name);
    }
    if (timeCol >= 0) v[timeCol] *= timeScale;
    return v;
}

namespace {
std::unique_ptr<std::istream> openFile(const std::string& path) {
    auto f = std::make_unique<std::ifstream>(path, std::ios::binary);
    if (!*f) throw InputError("time history file", path, "cannot be opened");
    return f;
}
std::uint64_t fileSize(const std::string& path) {
    std::ifstream f(path, std::ios::binary | std::ios::ate);
    return f ? static_cast<std::uint64_t>(f.tellg()) : 0;
}
std::string baseName(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}
}  // namespace

TimeHistoryCsvReader::TimeHistoryCsvReader(const std::string& path,
                                           const TimeHistoryCsvOptions& options)
    : TimeHistoryCsvReader(openFile(path), baseName(path), options, fileSize(path)) {}

TimeHistoryCsvReader::TimeHistoryCsvReader(std::unique_ptr<std::istream> in, std::string sourceName,
                                           const TimeHistoryCsvOptions& options,
                                           std::uint64_t totalBytes)
    : impl_(std::make_unique<Impl>()) {
    impl_->in = std::move(in);
    impl_->source = std::move(sourceName);
    impl_->opt = options;
    impl_->totalBytes = totalBytes;
    if (options.chunkFrames == 0) throw InputError("chunk frames", "0", "must be positive");
    if (!(options.sampleRateHz >= 0) || !std::isfinite(options.sampleRateHz))
        throw InputError("sample rate [Hz]", numtext::shortest(options.sampleRateHz),
                         "must be positive (0: the file's)");
    impl_->readHeader();
}

TimeHistoryCsvReader::~TimeHistoryCsvReader() = default;

const TimeHistory& TimeHistoryCsvReader::header() const { return impl_->header; }
std::size_t TimeHistoryCsvReader::framesRead() const { return impl_->frames; }
bool TimeHistoryCsvReader::sampleRateStated() const { return impl_->rateStated; }

double TimeHistoryCsvReader::fractionRead() const {
    if (impl_->totalBytes == 0) return -1.0;
    return std::min(1.0,
                    static_cast<double>(impl_->bytesRead) / static_cast<double>(impl_->totalBytes));
}

double TimeHistoryCsvReader::fittedSampleRateHz() const {
    const Impl& m = *impl_;
    if (m.timeCol < 0 || m.frames < 2 || !(m.m2I > 0) || !(m.cIT > 0)) return m.header.sampleRateHz;
    return m.m2I / m.cIT;  // 1 / slope of t against the row index
}

std::size_t TimeHistoryCsvReader::readChunk(std::size_t maxFrames,
                                            std::vector<std::vector<double>>& out) {
    Impl& m = *impl_;
    const std::size_t nch = m.channelCols.size();
    out.resize(nch);
    std::size_t got = 0;
    std::pair<int, std::string> l;
    while (got < maxFrames && m.dataLine(l)) {
        const std::vector<double> v = m.parseRow(l);
        if (m.timeCol >= 0) {
            const double t = v[m.timeCol];
            const double i = static_cast<double>(m.frames);
            if (m.frames == 0) m.t0 = t;
            const double expected = m.t0 + i * m.dt;
            if (!(std::fabs(t - expected) <= 0.5 * m.dt))
                throw InputError(
                    m.where(l.first) + " time", InputError::str(t),
                    "is off the uniform sampling grid t0 + i/fs = " + InputError::str(expected) +
                        " (missing, repeated or out-of-order samples?)");
            // Welford update of the (row index, time - t0) covariance.
            const double n = i + 1.0, x = i, y = t - m.t0;
            const double dx = x - m.meanI;
            m.meanI += dx / n;
            m.meanT += (y - m.meanT) / n;
            m.m2I += dx * (x - m.meanI);
            m.cIT += dx * (y - m.meanT);
        }
        for (std::size_t c = 0; c < nch; ++c) out[c].push_back(v[m.channelCols[c]]);
        ++m.frames;
        ++got;
    }
    return got;
}

namespace {
TimeHistory importAll(TimeHistoryCsvReader& r, const TimeHistoryCsvOptions& opt,
                      const ProgressCallback& progress, const std::string& source) {
    TimeHistory h = r.header();
    std::vector<std::vector<double>> data;
    std::size_t n = 0;
    while ((n = r.readChunk(opt.chunkFrames, data)) > 0) {
        if (progress) {
            const double f = r.fractionRead();
            if (!progress(f < 0 ? 0.0 : f, "read " + std::to_string(r.framesRead()) + " samples"))
                throw Cancelled();
        }
    }
    if (r.framesRead() == 0) csv::throwNoDataRows(source, true);
    for (std::size_t c = 0; c < h.channels.size(); ++c) h.channels[c].samples = std::move(data[c]);
    if (!r.sampleRateStated()) h.sampleRateHz = r.fittedSampleRateHz();
    if (progress && !progress(1.0, "read " + std::to_string(r.framesRead()) + " samples"))
        throw Cancelled();
    return h;
}
}  // namespace

TimeHistory readTimeHistoryCsv(const std::string& path, const TimeHistoryCsvOptions& options,
                               const ProgressCallback& progress) {
    TimeHistoryCsvReader r(path, options);
    return importAll(r, options, progress, baseName(path));
}

TimeHistory parseTimeHistoryCsv(const std::string& text, const TimeHistoryCsvOptions& options,
                                const ProgressCallback& progress) {
    TimeHistoryCsvReader r(std::make_unique<std::istringstream>(text), "time history CSV", options,
                           text.size());
    return importAll(r, options, progress, "time history CSV");
}

std::string formatTimeHistoryCsv(const TimeHistory& h) {
    h.validate();
    for (const auto& c : h.channels)
        if (isTimeName(c.name) || c.name.find_first_of(",\"\r\n") != std::string::npos ||
            c.name[0] == '#')
            throw InputError(
                "channel name", c.name,
                "cannot be written to a time-history CSV (time name, comma, quote or leading #)");
    std::ostringstream os;
    os.precision(17);
    for (const auto& n : h.notes) os << "# " << n << "\n";
    os << "# sample_rate_hz: " << h.sampleRateHz << "\n";
    os << "# start_time_s: " << h.startTimeS << "\n";
    if (h.simulated) os << "# simulated: true\n";
    os << "# units: time=s";
    for (const auto& c : h.channels)
        if (!c.unit.empty()) os << ", " << c.name << "=" << c.unit;
    os << "\n";
    std::vector<std::string> head = {"time"};
    for (const auto& c : h.channels) head.push_back(c.name);
    os << csv::joinRow(head) << "\n";
    // 17 significant digits as printf("%.17g") in the C locale, in any process locale.
    for (std::size_t i = 0; i < h.frames(); ++i) {
        os << numtext::significant(h.timeOf(i), 17);
        for (const auto& c : h.channels) os << ',' << numtext::significant(c.samples[i], 17);
        os << "\n";
    }
    return os.str();
}

}  // namespace flutter::signal
