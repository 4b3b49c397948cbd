#pragma once

#include <views/viewsexport.h>

#include <QWidget>

#include <utility>
#include <vector>

namespace kinema {

// The whole clip at a glance under the 3D timeline: a tick per key pose
// (gold chosen, green selected), the playhead, and the stretch the 3D view
// shows as a bright window. On a long clip the 3D view shows a readable
// window of key poses; this strip is how a user sees where that window is
// and gets anywhere else: a click or drag asks for that frame.
class KINEMA_VIEWS_EXPORT TimelineOverview : public QWidget {
    Q_OBJECT
public:
    explicit TimelineOverview(QWidget* parent = nullptr);

    void setClip(int frameCount, std::vector<int> keyFrames);
    void setSelection(int chosenKeyFrame, std::vector<int> selectedKeyFrames);
    void setPlayhead(int frame);
    // Frames the 3D view shows (fractional, may reach past the clip).
    void setShownRange(double first, double last);
    std::pair<double, double> shownRange() const { return {m_shownFirst, m_shownLast}; }

    double frameAtX(double x) const;
    double xOfFrame(double frame) const;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    void frameRequested(int frame);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;

private:
    void request(double x);

    int m_frameCount = 0;
    std::vector<int> m_keyFrames;
    int m_chosen = -1;
    std::vector<int> m_selected;
    int m_playhead = -1;
    double m_shownFirst = 0.0;
    double m_shownLast = 0.0;
};

}  // namespace kinema
