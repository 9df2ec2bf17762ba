#include "core/aero/AirfoilFrame.h"

#include "core/common/Error.h"
#include "core/io/Csv.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace flutter::aero {

double AirfoilFrame::reynolds(double a, double rho, double mu) const {
    return rho * mach * a * chord / mu;
}

namespace {
using csv::trim;

// The parameter comment `chord_m=.. mach=.. reduced_frequency=.. alpha_mean_deg=..
// alpha_amplitude_deg=..` (without its '#'), checked: the chord positive, 0 <= M < 1, k >= 0
// and the amplitude >= 0.
void readParameters(const std::string& c, const std::string& where, AirfoilFrame& f) {
    std::map<std::string, double> kv;
    std::istringstream ps(c);
    std::string tok;
    while (ps >> tok) {
        auto eq = tok.find('=');
        if (eq == std::string::npos)
            throw InputError(where, tok, "parameter must be written key=value");
        kv[tok.substr(0, eq)] = csv::toDouble(tok.substr(eq + 1), where + " " + tok.substr(0, eq));
    }
    for (const char* k :
         {"chord_m", "mach", "reduced_frequency", "alpha_mean_deg", "alpha_amplitude_deg"})
        if (!kv.count(k)) throw InputError(where, k, "parameter is missing");
    f.chord = kv["chord_m"];
    f.mach = kv["mach"];
    f.reducedFrequency = kv["reduced_frequency"];
    f.alphaMeanDeg = kv["alpha_mean_deg"];
    f.alphaAmplitudeDeg = kv["alpha_amplitude_deg"];
    if (!(f.chord > 0))
        throw InputError(where + " chord_m", InputError::str(f.chord), "must be positive");
    if (!(f.mach >= 0 && f.mach < 1))
        throw InputError(where + " mach", InputError::str(f.mach), "must lie in [0, 1)");
    if (!(f.reducedFrequency >= 0))
        throw InputError(where + " reduced_frequency", InputError::str(f.reducedFrequency),
                         "must not be negative");
    if (!(f.alphaAmplitudeDeg >= 0))
        throw InputError(where + " alpha_amplitude_deg", InputError::str(f.alphaAmplitudeDeg),
                         "must not be negative");
}

// One data row `cl|cm|cd,alpha_deg,value` appended to its loop.
void readDataRow(const std::vector<std::string>& r, const std::string& where, AirfoilFrame& f) {
    LoopPoint p{csv::toDouble(r[1], where + " alpha_deg"), csv::toDouble(r[2], where + " value")};
    if (std::fabs(p.alphaDeg) >= 90.0)
        throw InputError(where + " alpha_deg", r[1], "must lie within +-90 deg");
    if (r[0] == "cl")
        f.cl.push_back(p);
    else if (r[0] == "cm")
        f.cm.push_back(p);
    else if (r[0] == "cd")
        f.cd.push_back(p);
    else
        throw InputError(where + " quantity", r[0], "must be cl, cm or cd");
}

void requireComplete(const AirfoilFrame& f, const std::string& name, bool haveParams,
                     bool haveHeader) {
    if (!haveParams)
        throw InputError("frame " + name, "",
                         "has no parameter line '# chord_m=.. mach=.. reduced_frequency=.. "
                         "alpha_mean_deg=.. alpha_amplitude_deg=..'");
    if (!haveHeader)
        throw InputError("frame " + name, "", "has no header row quantity,alpha_deg,value");
    if (f.cl.empty() && f.cm.empty() && f.cd.empty())
        throw InputError("frame " + name, "", "holds no data rows");
}

}  // namespace

AirfoilFrame parseAirfoilFrame(const std::string& text, const std::string& name) {
    AirfoilFrame f;
    f.name = name;
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    bool haveParams = false, haveHeader = false;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::string where = "frame " + (name.empty() ? std::string("CSV") : name) + " line " +
                                  std::to_string(lineNo);
        if (trim(line).empty()) continue;
        if (line[0] == '#') {
            const std::string c = trim(line.substr(1));
            if (c.rfind("Source:", 0) == 0) {
                f.source = trim(c.substr(7));
            } else if (c.find("chord_m=") != std::string::npos) {
                readParameters(c, where, f);
                haveParams = true;
            } else if (f.description.empty()) {
                f.description = c;
            }
            continue;
        }
        const std::vector<std::string> r = csv::splitLine(line, where);
        if (r.size() != 3)
            throw InputError(where, line, "must have three fields: quantity,alpha_deg,value");
        if (!haveHeader) {
            if (r[0] != "quantity" || r[1] != "alpha_deg" || r[2] != "value")
                throw InputError(where, line, "header must be quantity,alpha_deg,value");
            haveHeader = true;
            continue;
        }
        readDataRow(r, where, f);
    }
    requireComplete(f, name, haveParams, haveHeader);
    return f;
}

AirfoilFrame readAirfoilFrame(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("frame file", path, "cannot be opened");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string base = path.substr(path.find_last_of('/') + 1);
    std::string name = base;
    if (base.rfind("frame_", 0) == 0 && base.size() > 10)
        name = base.substr(6, base.size() - 10);
    else if (auto dot = base.rfind('.'); dot != std::string::npos)
        name = base.substr(0, dot);
    return parseAirfoilFrame(ss.str(), name);
}

std::string formatAirfoilFrame(const AirfoilFrame& f) {
    std::ostringstream os;
    os.precision(10);
    os << "# " << (f.description.empty() ? "airfoil frame" : f.description) << "\n";
    if (!f.source.empty()) os << "# Source: " << f.source << "\n";
    os << "# chord_m=" << f.chord << " mach=" << f.mach
       << " reduced_frequency=" << f.reducedFrequency << " alpha_mean_deg=" << f.alphaMeanDeg
       << " alpha_amplitude_deg=" << f.alphaAmplitudeDeg << "\n";
    os << "quantity,alpha_deg,value\n";
    auto dump = [&](const char* q, const std::vector<LoopPoint>& v) {
        for (const auto& p : v) os << q << "," << p.alphaDeg << "," << p.value << "\n";
    };
    dump("cl", f.cl);
    dump("cm", f.cm);
    dump("cd", f.cd);
    return os.str();
}

}  // namespace flutter::aero
