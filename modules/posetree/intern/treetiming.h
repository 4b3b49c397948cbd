#pragma once

#include <vector>

namespace kinema::intern {

// A monotone cubic Hermite interpolant through (x, y) pairs, both strictly
// increasing (Fritsch and Carlson 1980, with the weighted harmonic mean
// tangents of Fritsch and Butland that PCHIP uses): the tangents stay inside
// the region where every segment is monotone, so a retimed cursor never runs
// backwards. Beyond the ends it continues along the end tangents (positive),
// so it stays invertible everywhere. Empty: the identity; one pair: a shift.
//
// The pairs are not stored here: the tangent at a knot depends only on its
// neighbours, so each evaluation finds its segment and derives them, which
// keeps CursorTrack's layout as its header declares it.
struct MonotoneCubic {
    static bool valid(const std::vector<double>& x, const std::vector<double>& y);
    static double value(const std::vector<double>& x, const std::vector<double>& y, double t);
    // The t with value(t) == s, to the last bit at the knots and within a few
    // ulps between them.
    static double inverse(const std::vector<double>& x, const std::vector<double>& y, double s);
};

}  // namespace kinema::intern
