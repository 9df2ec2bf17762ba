#include "ui/live/LiveModalEstimate.h"

#include "core/aeroelastic/AeroelasticModel.h"
#include "core/common/Error.h"
#include "db/SeriesMargin.h"

#include <cmath>

namespace flutter::ui {

struct LiveModalEstimator::Engine {
    std::unique_ptr<signal::OutputOnlyIdentifier> id;
    std::size_t frames = 0;               // received
    std::size_t enoughFrames = 0;         // the first identification's record
    std::size_t segmentFrames = 0;        // then one every segment
    std::vector<double> frame{0.0, 0.0};  // bending, torsion
};

LiveModalEstimator::LiveModalEstimator(LiveModalSetup setup) : setup_(std::move(setup)) {
    requirePositive("live identification sample rate [Hz]", setup_.sampleRateHz);
    requirePositive("live identification segment [s]", setup_.segmentS);
    if (setup_.segments < 3)
        throw InputError("live identification segments", std::to_string(setup_.segments),
                         "must be at least 3 (the jackknife's uncertainty)");
    snap_.enoughS = enoughS();
    worker_ = std::thread([this] { work(); });
}

LiveModalEstimator::~LiveModalEstimator() {
    {
        std::lock_guard<std::mutex> l(m_);
        stop_ = true;
    }
    wake_.notify_all();
    worker_.join();
}

void LiveModalEstimator::append(signal::SampleChunk chunk) {
    {
        std::lock_guard<std::mutex> l(m_);
        queue_.push_back(std::move(chunk));
        busy_ = true;
    }
    wake_.notify_all();
}

LiveModalSnapshot LiveModalEstimator::snapshot() const {
    std::lock_guard<std::mutex> l(m_);
    return snap_;
}

bool LiveModalEstimator::idle() const {
    std::lock_guard<std::mutex> l(m_);
    return !busy_ && queue_.empty();
}

// The bands (the model's roots at the run's speed) and the identifier; on failure the reason
// is published and the frames are only counted.
void LiveModalEstimator::prepare(Engine& e) {
    std::string error;
    std::vector<aeroelastic::LinearisedMode> roots;
    try {
        if (!setup_.specimen) throw std::runtime_error(setup_.noModel);
        const aeroelastic::AeroelasticModel model(*setup_.specimen, setup_.materials,
                                                  setup_.config);
        const auto lm = aeroelastic::linearisedModes(model, setup_.rootAngleRad, {setup_.velocity});
        if (lm.points.empty() || lm.points.front().modes.size() < 2)
            throw std::runtime_error("the model's modes at " + InputError::str(setup_.velocity) +
                                     " m/s: " + lm.status.reason);
        roots = lm.points.front().modes;
        const auto options = db::identificationOptions(roots);
        e.id = std::make_unique<signal::OutputOnlyIdentifier>(
            setup_.sampleRateHz, std::vector<std::string>{"bending", "torsion"}, options,
            setup_.segmentS);
        // A segment of the identifier is round(segment × fs') samples at the analysis rate fs'
        // = fs / decimation: that many frames times the decimation.
        const auto probe = e.id->identify();  // nothing yet: the set-up only
        const double perSegment = std::max(1.0, std::round(setup_.segmentS * probe.analysisRateHz));
        e.segmentFrames = std::size_t(perSegment) * std::size_t(std::max(1, probe.decimation));
        e.enoughFrames = e.segmentFrames * std::size_t(setup_.segments);
    } catch (const std::exception& ex) {
        error = ex.what();
        e.id.reset();
    }
    std::lock_guard<std::mutex> l(m_);
    snap_.setupError = error;
    snap_.model = roots;
    if (e.id) snap_.enoughS = double(e.enoughFrames) / setup_.sampleRateHz;
}

void LiveModalEstimator::feed(Engine& e, const signal::SampleChunk& k) {
    const auto& b = k.channels.at(std::size_t(setup_.bendingIndex));
    const auto& t = k.channels.at(std::size_t(setup_.torsionIndex));
    for (std::size_t i = 0; i < k.frames(); ++i) {
        ++e.frames;
        if (!e.id) continue;
        e.frame[0] = b[i];
        e.frame[1] = t[i];
        e.id->push(e.frame.data());
        if (e.frames < e.enoughFrames || (e.frames - e.enoughFrames) % e.segmentFrames != 0)
            continue;
        auto r = e.id->identify();  // on exactly the frames up to this segment's end
        std::lock_guard<std::mutex> l(m_);
        snap_.latest = std::move(r);
        snap_.identifiedAtS = double(e.frames) / setup_.sampleRateHz;
        snap_.identifiedSegments = int(e.frames / e.segmentFrames);
        ++snap_.identifications;
    }
    std::lock_guard<std::mutex> l(m_);
    snap_.receivedS = double(e.frames) / setup_.sampleRateHz;
}

void LiveModalEstimator::work() {
    Engine e;
    prepare(e);
    for (;;) {
        std::vector<signal::SampleChunk> chunks;
        {
            std::unique_lock<std::mutex> l(m_);
            if (queue_.empty()) busy_ = false;
            wake_.wait(l, [this] { return stop_ || !queue_.empty(); });
            if (stop_) return;
            chunks.swap(queue_);
            busy_ = true;
        }
        try {
            for (const auto& k : chunks) feed(e, k);
        } catch (const std::exception& ex) {  // never out of the thread: said, then counted only
            e.id.reset();
            std::lock_guard<std::mutex> l(m_);
            snap_.setupError = std::string("the identification failed: ") + ex.what();
        }
    }
}

namespace {

QString modeLine(const signal::IdentifiedMode& m, const QString& name, double coverage) {
    if (!m.found)
        return QString("%1 (%2): not found: %3")
            .arg(name, QString::fromStdString(m.label), QString::fromStdString(m.reason));
    QString s = QString("%1 (%2): %3 Hz, damping ratio %4 %")
                    .arg(name, QString::fromStdString(m.label))
                    .arg(m.frequencyHz, 0, 'f', 2)
                    .arg(100 * m.dampingRatio, 0, 'f', 2);
    if (m.dof > 0)
        s = QString("%1 (%2): %3 ± %4 Hz, damping ratio %5 ± %6 % (%7 % interval)")
                .arg(name, QString::fromStdString(m.label))
                .arg(m.frequencyHz, 0, 'f', 2)
                .arg(m.frequencyHalfWidth, 0, 'f', 2)
                .arg(100 * m.dampingRatio, 0, 'f', 2)
                .arg(100 * m.dampingHalfWidth, 0, 'f', 2)
                .arg(100 * coverage, 0, 'f', 0);
    else if (!m.reason.empty())
        s += " (" + QString::fromStdString(m.reason) + ")";
    return s;
}

}  // namespace

QString dampingText(const LiveModalSnapshot& s) {
    QString text = "Damping estimate";
    if (s.model.size() >= 2)
        text += QString(" (model there: bending %1 Hz, torsion %2 Hz)")
                    .arg(s.model[0].frequencyHz, 0, 'f', 2)
                    .arg(s.model[1].frequencyHz, 0, 'f', 2);
    text += ":\n";
    if (!s.setupError.empty())
        return text + "not identified: " + QString::fromStdString(s.setupError);
    if (!s.latest)
        return text + QString("collecting (%1 s of %2 s)")
                          .arg(s.receivedS, 0, 'f', 1)
                          .arg(s.enoughS, 0, 'f', 1);
    const auto& r = *s.latest;
    if (r.status.code == SolverReason::NoSolution)
        return text + "not identified: " + QString::fromStdString(r.status.reason);
    text += QString("SSI-cov on %1 s of record (%2 segments)\n")
                .arg(s.identifiedAtS, 0, 'f', 1)
                .arg(s.identifiedSegments);
    const auto find = [&](const char* label) -> const signal::IdentifiedMode* {
        for (const auto& m : r.modes)
            if (m.label == label) return &m;
        return nullptr;
    };
    if (const auto* t = find("1T")) text += modeLine(*t, "torsion-like", r.coverage) + "\n";
    if (const auto* b = find("1B")) text += modeLine(*b, "bending-like", r.coverage) + "\n";
    return text.trimmed();
}

}  // namespace flutter::ui
