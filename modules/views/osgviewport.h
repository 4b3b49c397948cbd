#pragma once

#include <QElapsedTimer>
#include <QOpenGLWidget>

#include <osg/Group>
#include <osg/ref_ptr>
#include <osgUtil/LineSegmentIntersector>
#include <osgViewer/GraphicsWindow>
#include <osgViewer/Viewer>

namespace kinema {

// OpenSceneGraph inside a QOpenGLWidget (there is no osgQt for Qt 6): an
// osgViewer::Viewer on a GraphicsWindowEmbedded, single threaded, rendered by
// viewer->frame() in paintGL on a compatibility-profile context (OSG here is a
// GL2 build and draws nothing on a Core profile). Draws on demand only:
// requestRedraw() schedules one frame; nothing renders while idle.
//
// Mouse and viewport coordinates are multiplied by devicePixelRatio(), so
// picking and the camera manipulator are right on high-DPI screens.
class OsgViewport : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit OsgViewport(QWidget* parent = nullptr);
    ~OsgViewport() override;

    osgViewer::Viewer* viewer() const { return m_viewer.get(); }
    osg::Group* sceneRoot() const { return m_root.get(); }

    // Intersections under a point in widget (logical) coordinates, nearest
    // first, restricted to nodes whose node mask shares a bit with `mask`.
    osgUtil::LineSegmentIntersector::Intersections pick(const QPoint& position, unsigned mask = ~0u);

    // Schedules one frame (coalesces repeated calls).
    void requestRedraw();

    // Wall time of the last viewer->frame() + glFinish() (ms), for benches;
    // glFinish runs only when measurePaint is on, as it stalls the pipeline.
    void setMeasurePaint(bool on) { m_measurePaint = on; }
    double lastPaintMilliseconds() const { return m_lastPaintMs; }

signals:
    // After each rendered frame.
    void frameRendered();

protected:
    void initializeGL() override;
    void resizeGL(int width, int height) override;
    void paintGL() override;
    // Mouse and wheel events go to the viewer's event queue (so the camera
    // manipulator sees them) unless a subclass consumes them first.
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;

    osgViewer::GraphicsWindowEmbedded* graphicsWindow() const { return m_window.get(); }
    qreal pixelRatio() const;

private:
    osg::ref_ptr<osgViewer::Viewer> m_viewer;
    osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> m_window;
    osg::ref_ptr<osg::Group> m_root;
    bool m_measurePaint = false;
    double m_lastPaintMs = 0.0;
};

}  // namespace kinema
