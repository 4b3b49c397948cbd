#pragma once

#include <string>

namespace kinema::bench {

// How a figure is written. One unit writes both the figure and its target, so
// the two can only be compared as they are shown.
enum class Unit {
    Seconds,      // "12.3 ms", "1.23 s"
    FineSeconds,  // "0.326 ms": figures far below seconds()'s 0.1 ms
    Megabytes,    // "95 MB"
    Ratio,        // "1.23x"
    Count,        // "3"
};

struct Figure {
    double value = 0.0;  // seconds for the time units
    Unit unit = Unit::Seconds;
};

// One line of a bench table: a name, the figure, its target and the verdict,
// then the peers. A row with a target holds the figure and the bound as numbers
// and its verdict is that comparison and nothing else, made on the figure as
// printed (a 16.0 ms figure meets "<= 16 ms"). A condition on another figure
// needs a row of its own, where that figure is shown.
class BenchRow {
public:
    enum class Verdict { None, Met, Missed };

    // The figure may be at most `bound` (in the figure's unit).
    static BenchRow atMost(std::string name, Figure figure, double bound, std::string peers = {});
    // The figure must be at least `bound`.
    static BenchRow atLeast(std::string name, Figure figure, double bound, std::string peers = {});
    // A measurement that did not complete: "failed", missed against its bound.
    static BenchRow failed(std::string name, Unit unit, double atMost, std::string peers = {});
    // A figure shown for information: no target, no verdict.
    static BenchRow shown(std::string name, std::string figure, std::string peers = {});

    const std::string& name() const { return m_name; }
    const std::string& figure() const { return m_figure; }
    const std::string& target() const { return m_target; }
    const std::string& peers() const { return m_peers; }
    Verdict verdict() const { return m_verdict; }

private:
    BenchRow() = default;
    static BenchRow judged(std::string name, Figure figure, bool atMost, double bound, std::string peers);

    std::string m_name, m_figure, m_target, m_peers;
    Verdict m_verdict = Verdict::None;
};

void printHeading(const std::string& title);
void printRow(const BenchRow& row);

// The figure as a row writes it.
std::string format(Figure figure);
std::string seconds(double s);
std::string fineSeconds(double s);
std::string megabytes(double mb);

}  // namespace kinema::bench
