#include "treetiming.h"

#include <motion/spline.h>

#include <algorithm>
#include <cmath>

namespace kinema::intern {

namespace {

double slope(const std::vector<double>& x, const std::vector<double>& y, size_t i)
{
    return (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
}

// Tangent dy/dx at knot i. Interior: the weighted harmonic mean of the two
// secants, which lies in (0, 3 min(d0, d1)], inside Fritsch-Carlson's
// monotone box. Ends: the end secant (ratio 1, also inside it).
double tangent(const std::vector<double>& x, const std::vector<double>& y, size_t i)
{
    const size_t n = x.size();
    if (i == 0)
        return slope(x, y, 0);
    if (i + 1 == n)
        return slope(x, y, n - 2);
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    const double d0 = slope(x, y, i - 1), d1 = slope(x, y, i);
    const double w0 = 2.0 * h1 + h0, w1 = h1 + 2.0 * h0;
    return (w0 + w1) / (w0 / d0 + w1 / d1);
}

double segmentValue(const std::vector<double>& x, const std::vector<double>& y, size_t i, double u)
{
    const double h = x[i + 1] - x[i];
    return hermite(y[i], tangent(x, y, i) * h, y[i + 1], tangent(x, y, i + 1) * h, u);
}

}  // namespace

bool MonotoneCubic::valid(const std::vector<double>& x, const std::vector<double>& y)
{
    if (x.size() != y.size())
        return false;
    for (size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
            return false;
        if (i > 0 && (!(x[i] > x[i - 1]) || !(y[i] > y[i - 1])))
            return false;
    }
    return true;
}

double MonotoneCubic::value(const std::vector<double>& x, const std::vector<double>& y, double t)
{
    const size_t n = x.size();
    if (n == 0 || std::isnan(t))
        return t;
    if (n == 1)
        return t + (y[0] - x[0]);
    if (t <= x.front())
        return t == x.front() ? y.front() : y.front() + (t - x.front()) * tangent(x, y, 0);
    if (t >= x.back())
        return t == x.back() ? y.back() : y.back() + (t - x.back()) * tangent(x, y, n - 1);
    const size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), t) - x.begin()) - 1;
    if (x[i] == t)
        return y[i];
    const double u = (t - x[i]) / (x[i + 1] - x[i]);
    // Rounding may push a value a hair outside the segment; clamping keeps
    // the whole curve non-decreasing.
    return std::clamp(segmentValue(x, y, i, u), y[i], y[i + 1]);
}

double MonotoneCubic::inverse(const std::vector<double>& x, const std::vector<double>& y, double s)
{
    const size_t n = x.size();
    if (n == 0 || std::isnan(s))
        return s;
    if (n == 1)
        return s - (y[0] - x[0]);
    if (s <= y.front())
        return s == y.front() ? x.front() : x.front() + (s - y.front()) / tangent(x, y, 0);
    if (s >= y.back())
        return s == y.back() ? x.back() : x.back() + (s - y.back()) / tangent(x, y, n - 1);
    const size_t i = static_cast<size_t>(std::upper_bound(y.begin(), y.end(), s) - y.begin()) - 1;
    if (y[i] == s)
        return x[i];
    // Bisection: the segment is monotone, so it converges without the
    // safeguards Newton would need where the slope touches zero.
    double lo = 0.0, hi = 1.0;
    for (int iteration = 0; iteration < 64 && hi - lo > 0.0; ++iteration) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi)
            break;
        (segmentValue(x, y, i, mid) < s ? lo : hi) = mid;
    }
    return x[i] + 0.5 * (lo + hi) * (x[i + 1] - x[i]);
}

}  // namespace kinema::intern
