#include "ui/views/RunsGridModel.h"

#include "core/common/Units.h"
#include "core/io/NumberText.h"
#include "core/lab/LabVocabulary.h"

namespace flutter::ui {
namespace {

using Run = lab::WindTunnelRun;
using Opt = std::optional<double>;
using Convert = double (*)(double);

double same(double v) { return v; }
QString q(const std::string& s) { return QString::fromStdString(s); }

// The typed text as a number: a decimal comma is read as a point (spreadsheets of a comma
// locale copy "12,5"); InputError(match, text, why) otherwise.
double parse(const QString& match, const QString& typed) {
    std::string why;
    const auto v = numtext::parseDouble(QString(typed).replace(',', '.').toStdString(), &why);
    if (!v) throw InputError(match.toStdString(), typed.toStdString(), why);
    return *v;
}

// A required number shown in its lab unit with `decimals` decimals.
RunColumn number(const QString& header, const QString& match, double Run::*field, Convert toLab,
                 Convert toSi, int decimals) {
    return {header, match,
            [=](const Run& r) { return q(numtext::fixed(toLab(r.*field), decimals)); },
            [=](Run& r, const QString& t) {
                if (t.isEmpty()) throw InputError(match.toStdString(), "", "is required");
                r.*field = toSi(parse(match, t));
            },
            [=](const Run& r) { return QVariant(r.*field); }};
}

// An optional number (empty when not recorded); `significant` > 0: that many significant
// digits instead of fixed decimals (raw bridge outputs, whose scale depends on the bridge).
RunColumn optional(const QString& header, const QString& match, Opt Run::*field, Convert toLab,
                   Convert toSi, int decimals, int significant = 0) {
    return {header, match,
            [=](const Run& r) {
                const Opt& v = r.*field;
                if (!v) return QString();
                return q(significant > 0 ? numtext::significant(toLab(*v), significant)
                                         : numtext::fixed(toLab(*v), decimals));
            },
            [=](Run& r, const QString& t) {
                r.*field = t.isEmpty() ? Opt() : Opt(toSi(parse(match, t)));
            },
            [=](const Run& r) { return (r.*field) ? QVariant(*(r.*field)) : QVariant(); }};
}

RunColumn text(const QString& header, const QString& match, std::string Run::*field) {
    return {header, match, [=](const Run& r) { return q(r.*field); },
            [=](Run& r, const QString& t) { r.*field = t.toStdString(); }, nullptr};
}

RunColumn sized(RunColumn c, RunColumnWidth width) {
    c.width = width;
    return c;
}

RunColumn flag(const QString& header, const QString& match, bool Run::*field) {
    return {header, match, [=](const Run& r) { return QString(r.*field ? "yes" : "no"); },
            [=](Run& r, const QString& t) {
                const QString v = t.toLower();
                if (v != "yes" && v != "no")
                    throw InputError(match.toStdString(), t.toStdString(), "must be yes or no");
                r.*field = v == "yes";
            },
            nullptr};
}

RunColumn calibrationId(const QString& header, std::int64_t Run::*field) {
    return {header,
            {},
            [=](const Run& r) { return r.*field ? QString::number(r.*field) : ""; },
            nullptr,
            [=](const Run& r) { return QVariant(static_cast<qlonglong>(r.*field)); }};
}

std::vector<RunColumn> identityColumns() {
    const auto tr = [](const char* s) { return RunsGridModel::tr(s); };
    return {
        {tr("Run"), "sequence", [](const Run& r) { return QString::number(r.sequence); }, nullptr,
         [](const Run& r) { return QVariant(r.sequence); }},
        {tr("Status"), "status", [](const Run& r) { return q(lab::toString(r.status)); },
         [](Run& r, const QString& t) {
             const auto s = lab::runStatusFromString(t.toStdString());
             // Finishing a running run here stamps its end now, as the run log's Complete and
             // Abort do (a complete run needs an end time).
             if (r.status == lab::RunStatus::Running && s != r.status && r.endedAt.empty())
                 r.endedAt = lab::nowIso();
             r.status = s;
         },
         nullptr},
        {tr("Data"), "data",
         [](const Run& r) { return QString(r.simulated ? "simulated" : "measured"); },
         [](Run& r, const QString& t) {
             if (t != "measured" && t != "simulated")
                 throw InputError("data", t.toStdString(), "must be measured or simulated");
             r.simulated = t == "simulated";
         },
         nullptr},
        sized(text(tr("Started"), "started at", &Run::startedAt), RunColumnWidth::Timestamp),
        sized(text(tr("Ended"), "ended at", &Run::endedAt), RunColumnWidth::Timestamp),
    };
}

std::vector<RunColumn> tunnelColumns() {
    const auto tr = [](const char* s) { return RunsGridModel::tr(s); };
    return {
        number(tr("Velocity [m/s]"), "velocity", &Run::velocity, same, same, 2),
        optional(tr("Manometer"), "manometer reading", &Run::manometerReading, same, same, 3),
        text(tr("Manometer unit"), "manometer unit", &Run::manometerUnit),
        optional(tr("Air temperature [°C]"), "air temperature", &Run::airTemperature,
                 units::kelvinToCelsius, units::celsiusToKelvin, 1),
        optional(tr("Air pressure [kPa]"), "air pressure", &Run::airPressure, units::paToKpa,
                 units::kpaToPa, 3),
        optional(tr("Air density [kg/m³]"), "air density", &Run::airDensity, same, same, 4),
        number(tr("Root angle [deg]"), "root angle", &Run::rootAngle, units::radToDeg,
               units::degToRad, 2),
    };
}

std::vector<RunColumn> bridgeColumns() {
    const auto tr = [](const char* s) { return RunsGridModel::tr(s); };
    std::vector<RunColumn> c = {{tr("Output unit"), "output unit",
                                 [](const Run& r) { return q(lab::toString(r.outputUnit)); },
                                 [](Run& r, const QString& t) {
                                     r.outputUnit = lab::outputUnitFromString(t.toStdString());
                                 },
                                 nullptr}};
    const std::pair<const char*, Opt Run::*> raw[] = {
        {"zero bending before", &Run::zeroBendingBefore},
        {"zero torsion before", &Run::zeroTorsionBefore},
        {"zero bending after", &Run::zeroBendingAfter},
        {"zero torsion after", &Run::zeroTorsionAfter},
        {"mean bending", &Run::meanBending},
        {"mean torsion", &Run::meanTorsion},
        {"oscillatory bending", &Run::oscBending},
        {"oscillatory torsion", &Run::oscTorsion}};
    for (const auto& [name, field] : raw) {
        QString header = QString(name);
        header[0] = header[0].toUpper();
        c.push_back(optional(header, name, field, same, same, 0, 6));
    }
    return c;
}

std::vector<RunColumn> tipColumns() {
    const auto tr = [](const char* s) { return RunsGridModel::tr(s); };
    return {
        optional(tr("Tip deflection mean [mm]"), "tip deflection mean", &Run::tipDeflectionMean,
                 units::mToMm, units::mmToM, 2),
        optional(tr("Tip deflection amplitude [mm]"), "tip deflection amplitude",
                 &Run::tipDeflectionAmplitude, units::mToMm, units::mmToM, 2),
        optional(tr("Tip twist mean [deg]"), "tip twist mean", &Run::tipTwistMean, units::radToDeg,
                 units::degToRad, 2),
        optional(tr("Tip twist amplitude [deg]"), "tip twist amplitude", &Run::tipTwistAmplitude,
                 units::radToDeg, units::degToRad, 2),
        flag(tr("Flutter"), "flutter observed", &Run::flutterObserved),
        flag(tr("Divergence"), "divergence observed", &Run::divergenceObserved),
        optional(tr("Frequency [Hz]"), "frequency", &Run::frequency, same, same, 2),
        calibrationId(tr("Bending calibration"), &Run::bendingCalibrationId),
        calibrationId(tr("Torsion calibration"), &Run::torsionCalibrationId),
        sized(text(tr("Abort reason"), "abort reason", &Run::abortReason),
              RunColumnWidth::FreeText),
        sized(text(tr("Notes"), "notes", &Run::notes), RunColumnWidth::FreeText),
    };
}

}  // namespace

const std::vector<RunColumn>& runColumns() {
    static const std::vector<RunColumn> columns = [] {
        std::vector<RunColumn> all;
        for (auto part : {identityColumns, tunnelColumns, bridgeColumns, tipColumns})
            for (auto& c : part()) all.push_back(std::move(c));
        return all;
    }();
    return columns;
}

int runColumnOf(const InputError& e) {
    const QString where = QString::fromStdString(e.field()).toLower();
    const auto& cols = runColumns();
    int best = -1, bestLen = 0;
    for (bool inside : {false, true}) {
        for (int i = 0; i < static_cast<int>(cols.size()); ++i) {
            const QString& m = cols[i].match;
            const bool hit = inside ? where.contains(m) : where.endsWith(m);
            if (!m.isEmpty() && hit && m.size() > bestLen) best = i, bestLen = int(m.size());
        }
        if (best >= 0) break;
    }
    return best;
}

RunsGridModel::RunsGridModel(QObject* parent) : QAbstractTableModel(parent) {}

void RunsGridModel::setRuns(std::vector<lab::WindTunnelRun> runs) {
    beginResetModel();
    runs_ = std::move(runs);
    endResetModel();
}

int RunsGridModel::rowOf(qint64 runId) const {
    for (int i = 0; i < static_cast<int>(runs_.size()); ++i)
        if (runs_[i].id == runId) return i;
    return -1;
}

int RunsGridModel::rowCount(const QModelIndex& p) const {
    return p.isValid() ? 0 : static_cast<int>(runs_.size());
}

int RunsGridModel::columnCount(const QModelIndex& p) const {
    return p.isValid() ? 0 : static_cast<int>(runColumns().size());
}

QVariant RunsGridModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const RunColumn& c = runColumns()[index.column()];
    const Run& r = runs_[index.row()];
    switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole: return c.show(r);
    case Qt::UserRole: return c.sortKey ? c.sortKey(r) : QVariant(c.show(r));
    case Qt::UserRole + 1: return static_cast<qlonglong>(r.id);
    case Qt::ToolTipRole:  // free text may be elided in its column: the whole of it
        return c.width == RunColumnWidth::FreeText && !c.show(r).isEmpty() ? QVariant(c.show(r))
                                                                           : QVariant();
    case Qt::TextAlignmentRole:
        return c.sortKey ? int(Qt::AlignRight | Qt::AlignVCenter)
                         : int(Qt::AlignLeft | Qt::AlignVCenter);
    default: return {};
    }
}

QVariant RunsGridModel::headerData(int section, Qt::Orientation o, int role) const {
    if (role != Qt::DisplayRole) return {};
    if (o == Qt::Vertical) return section + 1;
    return section < columnCount() ? runColumns()[section].header : QVariant();
}

Qt::ItemFlags RunsGridModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.isValid() && runColumns()[index.column()].read) f |= Qt::ItemIsEditable;
    return f;
}

bool RunsGridModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !index.isValid()) return false;
    const QString typed = value.toString().trimmed();
    if (typed == data(index, Qt::EditRole).toString()) return false;  // unchanged
    emit editRequested(index.row(), index.column(), typed);
    return false;  // the grid reloads from the database when the edit was written
}

}  // namespace flutter::ui
