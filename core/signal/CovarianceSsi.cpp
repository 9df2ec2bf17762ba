#include "core/signal/CovarianceSsi.h"

#include "core/common/Error.h"

#include <algorithm>

namespace flutter::signal {

CorrelationSums::CorrelationSums(std::size_t channels, int maxLag, std::size_t segmentLength)
    : channels_(channels), maxLag_(maxLag), segmentLength_(segmentLength) {
    if (channels == 0) throw InputError("correlation channels", "0", "need at least one");
    if (maxLag < 0) throw InputError("maximum lag", InputError::str(maxLag), "must be ≥ 0");
    if (segmentLength == 0) throw InputError("segment length", "0", "must be at least 1");
    ring_.assign(std::size_t(maxLag + 1) * channels, 0.0);
    shift_.assign(channels, 0.0);
}

CorrelationSums::Segment& CorrelationSums::segment(std::size_t index) {
    const std::size_t l = channels_, lags = std::size_t(maxLag_ + 1);
    while (segments_.size() <= index) {
        Segment s;
        s.products.assign(lags * l * l, 0.0);
        s.starts.assign(lags * l, 0.0);
        s.ends.assign(lags * l, 0.0);
        s.pairs.assign(lags, 0.0);
        s.sum.assign(l, 0.0);
        segments_.push_back(std::move(s));
    }
    return segments_[index];
}

void CorrelationSums::push(const double* frame) {
    const std::size_t l = channels_, span = std::size_t(maxLag_ + 1), n = samples_;
    if (n == 0) std::copy(frame, frame + l, shift_.begin());
    double* y = &ring_[(n % span) * l];
    for (std::size_t c = 0; c < l; ++c) y[c] = frame[c] - shift_[c];
    Segment& own = segment(n / segmentLength_);
    for (std::size_t c = 0; c < l; ++c) own.sum[c] += y[c];
    own.count += 1;
    const std::size_t lags = std::min<std::size_t>(n, std::size_t(maxLag_));
    Segment* s = nullptr;
    std::size_t current = std::size_t(-1);
    for (std::size_t i = 0; i <= lags; ++i) {
        const std::size_t k = n - i;  // the pair's earlier sample
        if (k / segmentLength_ != current) current = k / segmentLength_, s = &segment(current);
        const double* e = &ring_[(k % span) * l];
        double* p = &s->products[i * l * l];
        for (std::size_t a = 0; a < l; ++a)
            for (std::size_t b = 0; b < l; ++b) p[a * l + b] += y[a] * e[b];
        for (std::size_t c = 0; c < l; ++c)
            s->starts[i * l + c] += e[c], s->ends[i * l + c] += y[c];
        s->pairs[i] += 1;
    }
    ++samples_;
}

std::vector<Eigen::MatrixXd> CorrelationSums::correlations(int leaveOut) const {
    const auto l = Eigen::Index(channels_);
    const std::size_t ls = channels_;
    Eigen::VectorXd m = Eigen::VectorXd::Zero(l);
    double count = 0;
    for (std::size_t j = 0; j < segments_.size(); ++j) {
        if (int(j) == leaveOut) continue;
        for (std::size_t c = 0; c < ls; ++c) m(Eigen::Index(c)) += segments_[j].sum[c];
        count += segments_[j].count;
    }
    std::vector<Eigen::MatrixXd> r(std::size_t(maxLag_ + 1), Eigen::MatrixXd::Zero(l, l));
    if (count <= 0) return r;
    m /= count;
    for (std::size_t i = 0; i <= std::size_t(maxLag_); ++i) {
        Eigen::MatrixXd p = Eigen::MatrixXd::Zero(l, l);
        Eigen::VectorXd a = Eigen::VectorXd::Zero(l), b = Eigen::VectorXd::Zero(l);
        double n = 0;
        for (std::size_t j = 0; j < segments_.size(); ++j) {
            if (int(j) == leaveOut) continue;
            const Segment& s = segments_[j];
            for (std::size_t x = 0; x < ls; ++x) {
                a(Eigen::Index(x)) += s.starts[i * ls + x];
                b(Eigen::Index(x)) += s.ends[i * ls + x];
                for (std::size_t y = 0; y < ls; ++y)
                    p(Eigen::Index(x), Eigen::Index(y)) += s.products[(i * ls + x) * ls + y];
            }
            n += s.pairs[i];
        }
        if (n > 0) r[i] = (p - b * m.transpose() - m * a.transpose() + n * m * m.transpose()) / n;
    }
    return r;
}

Eigen::MatrixXd blockToeplitz(const std::vector<Eigen::MatrixXd>& r, int startLag, int blockRows) {
    if (r.empty() || startLag < 1 || blockRows < 1 ||
        std::size_t(startLag + 2 * blockRows - 2) >= r.size())
        throw InputError("block Toeplitz lags", InputError::str(startLag + 2 * blockRows - 2),
                         "must not exceed the largest correlation lag (" +
                             InputError::str(int(r.size()) - 1) + ")");
    const auto l = r.front().rows();
    Eigen::MatrixXd t(l * blockRows, l * blockRows);
    for (int a = 0; a < blockRows; ++a)
        for (int b = 0; b < blockRows; ++b)
            t.block(a * l, b * l, l, l) = r[std::size_t(startLag + blockRows - 1 + a - b)];
    return t;
}

}  // namespace flutter::signal
