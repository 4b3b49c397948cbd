#include "benchrow.h"

#include <cstdio>
#include <cstdlib>

namespace kinema::bench {

namespace {

// A figure's text and the number that text says, read back from it: the
// verdict compares what the reader sees.
struct Written {
    std::string text;
    double value = 0.0;
};

Written fixed(double scaled, int decimals, const char* suffix, double scale)
{
    char text[64];
    std::snprintf(text, sizeof text, "%.*f%s", decimals, scaled, suffix);
    return {text, std::strtod(text, nullptr) * scale};
}

Written write(Figure figure)
{
    const double v = figure.value;
    switch (figure.unit) {
    case Unit::Seconds:
        return v < 1.0 ? fixed(v * 1000.0, 1, " ms", 1e-3) : fixed(v, 2, " s", 1.0);
    case Unit::FineSeconds:
        return fixed(v * 1000.0, 3, " ms", 1e-3);
    case Unit::Megabytes:
        return fixed(v, 0, " MB", 1.0);
    case Unit::Ratio:
        return fixed(v, 2, "x", 1.0);
    case Unit::Count:
        return fixed(v, 0, "", 1.0);
    }
    return {"?", v};
}

// A bound in the shortest form of its unit: "<= 0.5 ms", "<= 3 s", "<= 1.5x".
std::string bound(const char* relation, double value, Unit unit)
{
    char text[64];
    switch (unit) {
    case Unit::Seconds:
    case Unit::FineSeconds:
        if (value < 1.0)
            std::snprintf(text, sizeof text, "%s %g ms", relation, value * 1000.0);
        else
            std::snprintf(text, sizeof text, "%s %g s", relation, value);
        break;
    case Unit::Megabytes:
        std::snprintf(text, sizeof text, "%s %g MB", relation, value);
        break;
    case Unit::Ratio:
        std::snprintf(text, sizeof text, "%s %gx", relation, value);
        break;
    case Unit::Count:
        std::snprintf(text, sizeof text, "%s %g", relation, value);
        break;
    }
    return text;
}

}  // namespace

BenchRow BenchRow::judged(std::string name, Figure figure, bool atMost, double limit, std::string peers)
{
    BenchRow row;
    row.m_name = std::move(name);
    row.m_peers = std::move(peers);
    const Written written = write(figure);
    row.m_figure = written.text;
    row.m_target = bound(atMost ? "<=" : ">=", limit, figure.unit);
    // NaN compares false either way: a figure that is not a number misses.
    const bool met = atMost ? written.value <= limit : written.value >= limit;
    row.m_verdict = met ? Verdict::Met : Verdict::Missed;
    return row;
}

BenchRow BenchRow::atMost(std::string name, Figure figure, double bound, std::string peers)
{
    return judged(std::move(name), figure, true, bound, std::move(peers));
}

BenchRow BenchRow::atLeast(std::string name, Figure figure, double bound, std::string peers)
{
    return judged(std::move(name), figure, false, bound, std::move(peers));
}

BenchRow BenchRow::failed(std::string name, Unit unit, double atMost, std::string peers)
{
    BenchRow row;
    row.m_name = std::move(name);
    row.m_figure = "failed";
    row.m_target = bound("<=", atMost, unit);
    row.m_peers = std::move(peers);
    row.m_verdict = Verdict::Missed;
    return row;
}

BenchRow BenchRow::shown(std::string name, std::string figure, std::string peers)
{
    BenchRow row;
    row.m_name = std::move(name);
    row.m_figure = std::move(figure);
    row.m_peers = std::move(peers);
    return row;
}

void printHeading(const std::string& title)
{
    std::printf("\n== %s\n", title.c_str());
    std::printf("%-48s %-22s %-12s %-7s %s\n", "", "kinema", "target", "verdict", "peers");
}

void printRow(const BenchRow& row)
{
    const char* verdict = row.verdict() == BenchRow::Verdict::Met      ? "met"
                          : row.verdict() == BenchRow::Verdict::Missed ? "MISSED"
                                                                       : "";
    std::printf("%-48s %-22s %-12s %-7s %s\n", row.name().c_str(), row.figure().c_str(), row.target().c_str(), verdict,
                row.peers().c_str());
    std::fflush(stdout);
}

std::string format(Figure figure)
{
    return write(figure).text;
}

std::string seconds(double s)
{
    return format({s, Unit::Seconds});
}

std::string fineSeconds(double s)
{
    return format({s, Unit::FineSeconds});
}

std::string megabytes(double mb)
{
    return format({mb, Unit::Megabytes});
}

}  // namespace kinema::bench
