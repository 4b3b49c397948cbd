#include "periodicity.h"

#include <motion/forwardkinematics.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace kinema {

namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>;  // column-major: one channel per column

// In-place iterative radix-2 FFT of a power-of-two size, on separate real
// and imaginary arrays (std::complex's multiply checks for NaN and stalls the
// loop). `cosines`/`sines` hold cos and sin of 2 pi k / size for k < size / 2,
// each from its own call so that no rounding accumulates. Unscaled.
struct Spectrum {
    std::vector<double> re, im;
};

void fft(Spectrum& a, const std::vector<double>& cosines, const std::vector<double>& sines, bool inverse)
{
    const size_t n = a.re.size();
    for (size_t i = 1, j = 0; i < n; ++i) {
        size_t bit = n >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j ^= bit;
        if (i < j) {
            std::swap(a.re[i], a.re[j]);
            std::swap(a.im[i], a.im[j]);
        }
    }
    const double sign = inverse ? 1.0 : -1.0;
    for (size_t len = 2; len <= n; len <<= 1) {
        const size_t half = len / 2, stride = n / len;
        for (size_t i = 0; i < n; i += len)
            for (size_t k = 0; k < half; ++k) {
                const double wr = cosines[k * stride], wi = sign * sines[k * stride];
                const size_t p = i + k, q = p + half;
                const double vr = a.re[q] * wr - a.im[q] * wi;
                const double vi = a.re[q] * wi + a.im[q] * wr;
                a.re[q] = a.re[p] - vr;
                a.im[q] = a.im[p] - vi;
                a.re[p] += vr;
                a.im[p] += vi;
            }
    }
}

// sum_c sum_t x_c(t) x_c(t+tau) for tau = 0 .. lags, through the power
// spectrum: zero-padded so the products do not wrap around, and two real
// channels per complex transform (|X1|^2 + |X2|^2 = (|Z(f)|^2 + |Z(-f)|^2) / 2
// for Z = FFT(x1 + i x2)).
std::vector<double> lagProducts(const Matrix& x, int lags)
{
    const size_t n = static_cast<size_t>(x.rows());
    size_t size = 1;
    while (size < 2 * n)
        size <<= 1;
    std::vector<double> cosines(size / 2), sines(size / 2);
    for (size_t k = 0; k < size / 2; ++k) {
        const double angle = 2.0 * std::numbers::pi * double(k) / double(size);
        cosines[k] = std::cos(angle);
        sines[k] = std::sin(angle);
    }
    std::vector<double> power(size, 0.0);
    Spectrum z{std::vector<double>(size), std::vector<double>(size)};
    for (Eigen::Index c = 0; c < x.cols(); c += 2) {
        const bool pair = c + 1 < x.cols();
        std::fill(z.re.begin(), z.re.end(), 0.0);
        std::fill(z.im.begin(), z.im.end(), 0.0);
        for (size_t t = 0; t < n; ++t) {
            z.re[t] = x(Eigen::Index(t), c);
            z.im[t] = pair ? x(Eigen::Index(t), c + 1) : 0.0;
        }
        fft(z, cosines, sines, false);
        for (size_t f = 0; f < size; ++f) {
            const size_t g = (size - f) % size;
            power[f] += 0.5 * (z.re[f] * z.re[f] + z.im[f] * z.im[f] + z.re[g] * z.re[g] + z.im[g] * z.im[g]);
        }
    }
    z.re = power;
    std::fill(z.im.begin(), z.im.end(), 0.0);
    fft(z, cosines, sines, true);
    std::vector<double> out(lags + 1);
    for (int tau = 0; tau <= lags; ++tau)
        out[tau] = z.re[tau] / static_cast<double>(size);
    return out;
}

// A line per channel, L_c(t) = offset_c + slope_c * t, taken off the signal.
struct Trend {
    Eigen::VectorXd offset, slope;
};

Trend leastSquaresTrend(const Matrix& x)
{
    const int n = static_cast<int>(x.rows());
    Trend trend{Eigen::VectorXd::Zero(x.cols()), Eigen::VectorXd::Zero(x.cols())};
    const double tMean = 0.5 * (n - 1);
    Eigen::VectorXd time(n);
    for (int t = 0; t < n; ++t)
        time[t] = t - tMean;
    const double tt = time.squaredNorm();
    for (Eigen::Index c = 0; c < x.cols(); ++c) {
        const double mean = x.col(c).mean();
        const double slope = tt > 0.0 ? time.dot(x.col(c)) / tt : 0.0;
        trend.slope[c] = slope;
        trend.offset[c] = mean - slope * tMean;
    }
    return trend;
}

// The line through the means of the first and the last `period` frames.
Trend periodMeansTrend(const Matrix& x, int period)
{
    const int n = static_cast<int>(x.rows());
    period = std::clamp(period, 1, n);
    Trend trend{Eigen::VectorXd::Zero(x.cols()), Eigen::VectorXd::Zero(x.cols())};
    const double c0 = 0.5 * (period - 1);
    const double c1 = n - period + c0;
    for (Eigen::Index c = 0; c < x.cols(); ++c) {
        const double m0 = x.col(c).head(period).mean();
        const double m1 = x.col(c).tail(period).mean();
        const double slope = c1 > c0 ? (m1 - m0) / (c1 - c0) : 0.0;
        trend.slope[c] = slope;
        trend.offset[c] = m0 - slope * c0;
    }
    return trend;
}

// The signal with its lag products computed once. Detrending by any line per
// channel changes the lag products by terms of partial sums of the signal
// weighted by the lines' coefficients, so each detrended autocorrelation
// costs O(channels * frames + lags), not a new transform.
class Autocorrelation {
public:
    Autocorrelation(const Matrix& x, int lags)
        : m_x(x)
        , m_products(lagProducts(x, lags))
    {
    }

    // Normalised autocorrelation of x - trend for tau = 0 .. lags, or empty
    // when the detrended signal is flat.
    std::vector<double> normalized(const Trend& trend) const
    {
        const Eigen::Index n = m_x.rows();
        const int lags = static_cast<int>(m_products.size()) - 1;
        // Per frame: |x(t) - L(t)|^2, sum_c offset_c x_c(t), sum_c slope_c x_c(t).
        std::vector<double> energy(n + 1, 0.0), byOffset(n + 1, 0.0), bySlope(n + 1, 0.0), bySlopeT(n + 1, 0.0);
        for (Eigen::Index c = 0; c < m_x.cols(); ++c) {  // column by column: the matrix is column-major
            const double a = trend.offset[c], b = trend.slope[c];
            for (Eigen::Index t = 0; t < n; ++t) {
                const double v = m_x(t, c);
                const double d = v - a - b * double(t);
                energy[t + 1] += d * d;
                byOffset[t + 1] += a * v;
                bySlope[t + 1] += b * v;
            }
        }
        // Prefix sums over frames.
        for (Eigen::Index t = 0; t < n; ++t) {
            bySlopeT[t + 1] = bySlopeT[t] + double(t) * bySlope[t + 1];
            energy[t + 1] += energy[t];
            byOffset[t + 1] += byOffset[t];
            bySlope[t + 1] += bySlope[t];
        }
        // A signal that is flat after detrending (a ramp, a held pose) has no cycle.
        if (!(energy[n] > 1e-18 * double(n)))
            return {};
        const double aa = trend.offset.squaredNorm(), ab = trend.offset.dot(trend.slope),
                     bb = trend.slope.squaredNorm();
        std::vector<double> r(lags + 1);
        for (int tau = 0; tau <= lags; ++tau) {
            // sum over t < M = n - tau of (x(t) - L(t)) . (x(t + tau) - L(t + tau)), with
            // L(t) = a + b t: the raw products minus x(t) L(t + tau) and x(t + tau) L(t),
            // plus L(t) L(t + tau).
            const Eigen::Index m = n - tau;
            const double overlap = double(m);
            const double sumT = overlap * (overlap - 1.0) / 2.0;
            const double sumTT = (overlap - 1.0) * overlap * (2.0 * overlap - 1.0) / 6.0;
            double num = m_products[tau];
            num -= byOffset[m] + tau * bySlope[m] + bySlopeT[m];
            num -= (byOffset[n] - byOffset[tau]) + (bySlopeT[n] - bySlopeT[tau]) - tau * (bySlope[n] - bySlope[tau]);
            num += overlap * (aa + tau * ab) + (2.0 * ab + tau * bb) * sumT + bb * sumTT;
            const double den = std::sqrt(energy[m] * (energy[n] - energy[tau]));
            r[tau] = den > 1e-300 ? std::clamp(num / den, -1.0, 1.0) : 0.0;
        }
        return r;
    }

private:
    const Matrix& m_x;
    std::vector<double> m_products;
};

struct Peak {
    double lag = 0.0;    // sub-frame
    double value = 0.0;  // r at the refined lag
};

// The first strong autocorrelation peak after the zero-lag lobe (see the header).
std::optional<Peak> findPeak(const std::vector<double>& r, int maxLag, int minPeriod)
{
    if (r.size() < static_cast<size_t>(maxLag) + 2)
        return std::nullopt;
    int zero = 1;
    while (zero <= maxLag && r[zero] >= 0.0)
        ++zero;
    if (zero > maxLag)
        return std::nullopt;  // never leaves the zero-lag lobe: a drift, not a cycle

    std::vector<int> peaks;
    double highest = -1.0;
    for (int tau = std::max(zero, minPeriod); tau <= maxLag; ++tau) {
        if (r[tau] >= r[tau - 1] && r[tau] > r[tau + 1] && r[tau] > 0.0) {
            peaks.push_back(tau);
            highest = std::max(highest, r[tau]);
        }
    }
    if (peaks.empty())
        return std::nullopt;
    int best = peaks.front();
    for (int tau : peaks)
        if (r[tau] >= Periodicity::kPeakFraction * highest) {
            best = tau;
            break;
        }

    // Parabola through the three samples around the peak: vertex offset in [-0.5, 0.5].
    const double a = r[best - 1], b = r[best], c = r[best + 1];
    const double curvature = a - 2.0 * b + c;
    Peak peak{double(best), b};
    if (curvature < -1e-15) {
        const double offset = std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
        peak.lag += offset;
        peak.value = b - 0.25 * (a - c) * offset;
    }
    return peak;
}

}  // namespace

Periodicity::Estimate Periodicity::estimateSignal(std::span<const double> samples, int frameCount, int channelCount,
                                                  const Options& options)
{
    Estimate none;
    if (frameCount <= 0 || channelCount <= 0 || samples.size() < static_cast<size_t>(frameCount) * channelCount)
        return none;
    const double minCycles = std::isfinite(options.minCycles) ? std::max(1.0, options.minCycles) : 1.5;
    const int minPeriod = std::max(2, options.minPeriod);
    // Lags up to maxLag are candidates; one spare lag beyond it feeds the parabola.
    const int maxLag = std::min(static_cast<int>(std::floor(frameCount / minCycles)), frameCount - 2);
    if (maxLag < minPeriod + 1)
        return none;

    // Frame-major samples into channel columns, a block of frames at a time
    // so that neither side is walked with a stride of the whole signal.
    Matrix x(frameCount, channelCount);
    constexpr int kBlock = 64;
    for (int t0 = 0; t0 < frameCount; t0 += kBlock) {
        const int t1 = std::min(frameCount, t0 + kBlock);
        for (int c = 0; c < channelCount; ++c)
            for (int t = t0; t < t1; ++t) {
                const double v = samples[static_cast<size_t>(t) * channelCount + c];
                x(t, c) = std::isfinite(v) ? v : 0.0;
            }
    }
    // Centred first, so that the detrending corrections below never subtract
    // large numbers from each other.
    x.rowwise() -= x.colwise().mean();

    const Autocorrelation autocorrelation(x, maxLag + 1);
    std::optional<Peak> peak = findPeak(autocorrelation.normalized(leastSquaresTrend(x)), maxLag, minPeriod);
    if (!peak)
        return none;
    // The least-squares line of a few cycles is tilted by the cycles themselves
    // (by 4% of the period at 1.6 cycles). A line through the means of the
    // first and last period-long windows is exactly the drift of a periodic
    // signal, so estimate again with that until the period settles (one or
    // two rounds in practice).
    for (int round = 0; round < 4; ++round) {
        const int period = static_cast<int>(std::lround(peak->lag));
        const std::optional<Peak> refined =
            findPeak(autocorrelation.normalized(periodMeansTrend(x, period)), maxLag, minPeriod);
        if (!refined)
            break;
        peak = refined;
        if (std::lround(refined->lag) == period)
            break;
    }

    Estimate result;
    result.confidence = std::clamp(peak->value, 0.0, 1.0);
    if (result.confidence < options.minConfidence || peak->lag * minCycles > frameCount + 1e-9)
        return result;
    result.found = true;
    result.period = peak->lag;
    return result;
}

Periodicity::Estimate Periodicity::estimate(const Motion& motion, int first, int last, const JointMask& mask,
                                            const Options& options)
{
    const int frames = motion.frameCount();
    if (frames <= 0 || motion.jointCount() <= 0)
        return {};
    if (first > last)
        std::swap(first, last);
    first = std::clamp(first, 0, frames - 1);
    last = std::clamp(last, 0, frames - 1);
    const int n = last - first + 1;

    std::vector<int> joints;
    for (int j = 0; j < motion.jointCount(); ++j)
        if (mask.size() == 0 || mask.contains(j))
            joints.push_back(j);
    if (joints.empty())
        return {};

    const int channels = 3 * static_cast<int>(joints.size());
    std::vector<double> samples(static_cast<size_t>(n) * channels);
    if (options.signal == Signal::Rotations) {
        for (size_t k = 0; k < joints.size(); ++k) {
            const int j = joints[k];
            // Mean rotation: normalised sum in one hemisphere, fine for the
            // spread a joint has within one interval.
            const Eigen::Quaterniond reference = motion.rotation(first, j);
            Eigen::Vector4d sum = Eigen::Vector4d::Zero();
            for (int t = 0; t < n; ++t)
                sum += alignedTo(motion.rotation(first + t, j), reference).coeffs();
            Eigen::Quaterniond mean = reference;
            if (sum.norm() > 1e-9)
                mean = Eigen::Quaterniond(Eigen::Vector4d(sum.normalized()));
            const Eigen::Quaterniond inverse = mean.conjugate();
            for (int t = 0; t < n; ++t) {
                const Eigen::Vector3d v = quaternionLog((inverse * motion.rotation(first + t, j)).normalized());
                for (int a = 0; a < 3; ++a)
                    samples[static_cast<size_t>(t) * channels + 3 * k + a] = v[a];
            }
        }
    } else {
        const auto positions = forwardKinematicsRange(motion, first, n);
        const size_t points = motion.skeleton().pointCount();
        const double height = motion.skeleton().height();
        const double scale = height > 1e-9 ? 1.0 / height : 1.0;
        for (int t = 0; t < n; ++t) {
            const Eigen::Quaterniond rootInverse = motion.rotation(first + t, 0).conjugate();
            const Eigen::Vector3d root = positions[t * points];
            for (size_t k = 0; k < joints.size(); ++k) {
                const Eigen::Vector3d p = scale * (rootInverse * (positions[t * points + joints[k]] - root));
                for (int a = 0; a < 3; ++a)
                    samples[static_cast<size_t>(t) * channels + 3 * k + a] = p[a];
            }
        }
    }
    return estimateSignal(samples, n, channels, options);
}

Periodicity::Estimate Periodicity::estimate(const Motion& motion, int first, int last, BodyPart part,
                                            const Options& options)
{
    const JointMask mask = motion.skeleton().bodyPartMask(part);
    if (mask.empty())
        return {};  // the roles that define the part are missing: no signal to look at
    return estimate(motion, first, last, mask, options);
}

}  // namespace kinema
