#pragma once

// The curve editor's palette, metrics and tick arithmetic, shared by its
// interaction code (curveeditorview.cpp) and its painting (curveeditorpaint.cpp).

#include <QColor>
#include <QCoreApplication>
#include <QFont>
#include <QString>

#include <algorithm>
#include <cmath>

namespace kinema::intern {

// A dark plot, as animators know from graph editors: the curves carry the
// colour.
inline const QColor kBackground(0x1d, 0x1f, 0x23);
inline const QColor kLaneBackground(0x25, 0x28, 0x2d);
inline const QColor kGridMinor(0x2d, 0x31, 0x37);
inline const QColor kGridMajor(0x37, 0x3c, 0x44);
inline const QColor kZeroLine(0x55, 0x5b, 0x66);
inline const QColor kText(0xb9, 0xbe, 0xc7);
inline const QColor kTextDim(0x80, 0x86, 0x90);
inline const QColor kKeyLine(0x4c, 0x52, 0x5c);
inline const QColor kSelectedKey(0xd9, 0xa4, 0x3c);
inline const QColor kChosenKey(0xff, 0xc2, 0x4d);
inline const QColor kBarFill(0xd9, 0xa4, 0x3c, 70);
inline const QColor kBarEnd(0xe0, 0x50, 0x4a);
inline const QColor kPlayhead(0x3f, 0xc6, 0xff);
// The cursor timing channel: apart from the rotation and translation colours.
inline const QColor kTimingCurve(0xc4, 0x9a, 0xf2);
inline const QColor kChannelColours[6] = {QColor(0xea, 0x5a, 0x5d), QColor(0x6c, 0xc7, 0x6a), QColor(0x5c, 0x9d, 0xf2),
                                          QColor(0xf0, 0x8c, 0x8e), QColor(0x9e, 0xdb, 0x9c), QColor(0x93, 0xbf, 0xf7)};

inline constexpr double kLeftMargin = 64.0;
inline constexpr double kRightMargin = 14.0;
inline constexpr double kRulerHeight = 26.0;
inline constexpr double kBarStripHeight = 12.0;
inline constexpr double kLaneGap = 10.0;
inline constexpr double kBottomMargin = 10.0;
inline constexpr double kHandleRadius = 4.5;
inline constexpr double kHandlePickRadius = 8.0;
inline constexpr double kMinFrameSpan = 2.0;

// 1, 2 or 5 times a power of ten, the nearest to `rough` (in ratio), so ticks
// land close to the spacing asked for.
inline double niceStep(double rough)
{
    if (!(rough > 0.0) || !std::isfinite(rough))
        return 1.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(rough)));
    const double f = rough / magnitude;
    return magnitude * (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0);
}

inline QString valueLabel(double value, double step, bool degrees)
{
    const int decimals = step >= 1.0 ? 0 : std::min(4, static_cast<int>(std::ceil(-std::log10(step))));
    if (std::abs(value) < step * 1e-6)
        value = 0.0;
    QString text = QString::number(value, 'f', decimals);
    if (degrees)
        text += QChar(0x00B0);
    return text;
}

inline QString channelName(int channel)
{
    static const char* const names[] = {
        QT_TRANSLATE_NOOP("kinema::CurveEditorView", "Rot X"), QT_TRANSLATE_NOOP("kinema::CurveEditorView", "Rot Y"),
        QT_TRANSLATE_NOOP("kinema::CurveEditorView", "Rot Z"), QT_TRANSLATE_NOOP("kinema::CurveEditorView", "Pos X"),
        QT_TRANSLATE_NOOP("kinema::CurveEditorView", "Pos Y"), QT_TRANSLATE_NOOP("kinema::CurveEditorView", "Pos Z")};
    return QCoreApplication::translate("kinema::CurveEditorView", names[channel]);
}

// The smaller font of ticks, labels and the legend.
inline QFont tickFont(const QFont& base)
{
    QFont small = base;
    small.setPointSizeF(std::max(7.0, base.pointSizeF() * 0.85));
    return small;
}

}  // namespace kinema::intern
