#include "core/structure/ModeShape.h"

#include "core/common/Error.h"

#include <array>
#include <cmath>
#include <unordered_map>

namespace flutter::structure {

ModeGrid sampleModeShape(const StructuralModel& m, const Eigen::VectorXd& q, int nx, int ny) {
    if (nx < 2 || nx > 2000)
        throw InputError("grid points along the span", std::to_string(nx), "must lie in 2..2000");
    if (ny < 2 || ny > 2000)
        throw InputError("grid points along the chord", std::to_string(ny), "must lie in 2..2000");
    if (q.size() != m.size())
        throw InputError("modal amplitudes", std::to_string(q.size()) + " values",
                         "must have one per mode");
    ModeGrid g;
    g.w.resize(ny, nx);
    g.clampedFirstColumn = true;
    for (int i = 0; i < nx; ++i) g.x.push_back(m.length * double(i) / (nx - 1));
    for (int j = 0; j < ny; ++j) g.y.push_back(m.chord * (-0.5 + double(j) / (ny - 1)));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) g.w(j, i) = m.deflection(q, g.x[i], g.y[j]);
    return g;
}

namespace {

// Edge ids: horizontal edge (i,j)-(i+1,j) → 2(j·nx + i), vertical (i,j)-(i,j+1) → 2(j·nx + i) + 1.
struct Crossings {
    const ModeGrid& g;
    int nx;
    std::unordered_map<long, Eigen::Vector2d> points;

    // The value the contouring uses: on a clamped grid the clamp column takes column 1's.
    double w(int i, int j) const { return g.w(j, i == 0 && g.clampedFirstColumn ? 1 : i); }
    bool pos(int i, int j) const { return w(i, j) >= 0; }
    long hEdge(int i, int j) { return add(2L * (long(j) * nx + i), i, j, i + 1, j); }
    long vEdge(int i, int j) { return add(2L * (long(j) * nx + i) + 1, i, j, i, j + 1); }
    long add(long id, int i0, int j0, int i1, int j1) {
        if (!points.count(id)) {
            const double a = w(i0, j0), b = w(i1, j1), t = a / (a - b);
            points[id] = Eigen::Vector2d(g.x[i0] + t * (g.x[i1] - g.x[i0]),
                                         g.y[j0] + t * (g.y[j1] - g.y[j0]));
        }
        return id;
    }
};

}  // namespace

std::vector<Polyline> nodeLines(const ModeGrid& g) {
    const int nx = static_cast<int>(g.x.size()), ny = static_cast<int>(g.y.size());
    if (g.w.rows() != ny || g.w.cols() != nx || nx < 2 || ny < 2)
        throw InputError("mode grid", std::to_string(g.w.rows()) + "x" + std::to_string(g.w.cols()),
                         "must match its x and y coordinates (at least 2 each)");
    Crossings c{g, nx, {}};
    std::vector<std::array<long, 2>> segs;
    for (int j = 0; j + 1 < ny; ++j) {
        for (int i = 0; i + 1 < nx; ++i) {
            const bool p00 = c.pos(i, j), p10 = c.pos(i + 1, j), p11 = c.pos(i + 1, j + 1),
                       p01 = c.pos(i, j + 1);
            std::vector<long> e;  // crossings in the order bottom, right, top, left
            if (p00 != p10) e.push_back(c.hEdge(i, j));
            if (p10 != p11) e.push_back(c.vEdge(i + 1, j));
            if (p01 != p11) e.push_back(c.hEdge(i, j + 1));
            if (p00 != p01) e.push_back(c.vEdge(i, j));
            if (e.size() == 2) {
                segs.push_back({e[0], e[1]});
            } else if (e.size() == 4) {  // saddle: bottom, right, top, left all crossed
                const bool centre =
                    0.25 * (c.w(i, j) + c.w(i + 1, j) + c.w(i + 1, j + 1) + c.w(i, j + 1)) >= 0;
                // if the centre has the sign of corner 00, corner 00's region connects to 11's:
                // separate the corners 10 and 01 instead
                if (centre == p00) {
                    segs.push_back({e[0], e[1]});  // cuts off corner 10
                    segs.push_back({e[2], e[3]});  // cuts off corner 01
                } else {
                    segs.push_back({e[3], e[0]});  // cuts off corner 00
                    segs.push_back({e[1], e[2]});  // cuts off corner 11
                }
            }
        }
    }
    // Join segments sharing an edge crossing.
    std::unordered_map<long, std::vector<int>> at;
    for (int s = 0; s < static_cast<int>(segs.size()); ++s)
        for (long id : segs[s]) at[id].push_back(s);
    std::vector<bool> used(segs.size(), false);
    std::vector<Polyline> lines;
    auto walk = [&](int s, long start) {
        Polyline p{c.points.at(start)};
        long cur = start;
        while (s >= 0 && !used[s]) {
            used[s] = true;
            const long next = segs[s][0] == cur ? segs[s][1] : segs[s][0];
            p.push_back(c.points.at(next));
            cur = next;
            int ns = -1;
            for (int t : at.at(cur))
                if (!used[t]) ns = t;
            s = ns;
        }
        lines.push_back(p);
    };
    for (auto& [id, list] : at)  // open lines start at a crossing used once (the grid boundary)
        if (list.size() == 1 && !used[list[0]]) walk(list[0], id);
    for (int s = 0; s < static_cast<int>(segs.size()); ++s)  // closed loops
        if (!used[s]) walk(s, segs[s][0]);
    return lines;
}

double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return mac(a, b, Eigen::MatrixXd::Identity(a.size(), a.size()));
}

double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::MatrixXd& W) {
    if (a.size() != b.size() || W.rows() != a.size() || W.cols() != a.size())
        throw InputError("MAC vectors",
                         std::to_string(a.size()) + " and " + std::to_string(b.size()),
                         "must have the same length (and match the weight matrix)");
    const double ab = a.dot(W * b), aa = a.dot(W * a), bb = b.dot(W * b);
    if (!(aa > 0 && bb > 0)) throw InputError("MAC vectors", "zero", "must be non-zero");
    return ab * ab / (aa * bb);
}

}  // namespace flutter::structure
