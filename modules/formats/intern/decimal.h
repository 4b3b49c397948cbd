#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace kinema::intern {

enum class DecimalStatus : unsigned char { Ok, Bad, OutOfRange };

inline bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// Parses one decimal number starting at `p` and advances `p` past it. The
// token must end at `end`, a blank or a newline. Accepts an optional sign,
// digits with or without a leading '.', and an exponent ("1e-05"); refuses
// nan, inf, hex and everything else. The result is correctly rounded: the
// common mocap token (at most 15 significant digits and a small exponent) is
// converted exactly with one multiplication or division of exact doubles
// (Clinger's fast path), which is what makes this several times faster than
// std::from_chars; anything longer goes to std::from_chars.
inline DecimalStatus parseDecimal(const char*& p, const char* end, double& out)
{
    static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const char* s = p;
    bool negative = false;
    if (s != end && (*s == '-' || *s == '+')) {
        negative = *s == '-';
        ++s;
    }
    const char* digitsBegin = s;
    // Up to 19 digits fit in 64 bits whatever they are, so the loops need not
    // tell leading zeros from significant digits; longer tokens (the mantissa
    // wrapped, which is defined for unsigned) go to from_chars below.
    uint64_t mantissa = 0;
    while (s != end && static_cast<unsigned char>(*s - '0') < 10) {
        mantissa = mantissa * 10 + static_cast<unsigned>(*s - '0');
        ++s;
    }
    ptrdiff_t digitCount = s - digitsBegin;
    int64_t exponent = 0;
    if (s != end && *s == '.') {
        ++s;
        const char* fractionBegin = s;
        while (s != end && static_cast<unsigned char>(*s - '0') < 10) {
            mantissa = mantissa * 10 + static_cast<unsigned>(*s - '0');
            ++s;
        }
        digitCount += s - fractionBegin;
        exponent = -(s - fractionBegin);
    }
    if (digitCount == 0)
        return DecimalStatus::Bad;
    const bool truncated = digitCount > 19;
    if (s != end && (*s == 'e' || *s == 'E')) {
        ++s;
        bool negativeExponent = false;
        if (s != end && (*s == '-' || *s == '+')) {
            negativeExponent = *s == '-';
            ++s;
        }
        if (s == end || static_cast<unsigned char>(*s - '0') >= 10)
            return DecimalStatus::Bad;
        int value = 0;
        while (s != end && static_cast<unsigned char>(*s - '0') < 10) {
            if (value < 100000)  // saturate: far beyond any double, and no overflow
                value = value * 10 + (*s - '0');
            ++s;
        }
        exponent += negativeExponent ? -value : value;
    }
    if (s != end && !isBlank(*s) && *s != '\n')
        return DecimalStatus::Bad;

    double value;
    if (!truncated && mantissa == 0) {
        value = 0.0;
    } else if (!truncated && mantissa <= (uint64_t(1) << 53) && exponent >= -22 && exponent <= 22) {
        value = static_cast<double>(mantissa);
        value = exponent >= 0 ? value * kPow10[exponent] : value / kPow10[-exponent];
    } else {
        // from_chars takes no sign; the syntax was checked above, so it sees
        // digits, a point and an exponent only.
        const auto result = std::from_chars(digitsBegin, s, value, std::chars_format::general);
        if (result.ec != std::errc() || result.ptr != s || !std::isfinite(value))
            return DecimalStatus::OutOfRange;
    }
    out = negative ? -value : value;
    p = s;
    return DecimalStatus::Ok;
}

}  // namespace kinema::intern
