#pragma once

#include <views/viewsexport.h>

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
class KINEMA_VIEWS_EXPORT OsgViewport : public QOpenGLWidget {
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

    // Window coordinates for OSG (device pixels, origin bottom-left, the
    // convention of osgUtil::Intersector::WINDOW) of a point in widget
    // (logical, origin top-left) coordinates.
    static osg::Vec2d windowCoordinates(const QPointF& logical, qreal devicePixelRatio, int deviceHeight);
    // Where a scene point appears in widget (logical) coordinates through the
    // current camera; `visible` (optional) says whether it is in front of the
    // camera and inside the view.
    QPointF projectToWidget(const osg::Vec3d& world, bool* visible = nullptr) const;
    // The scene-space ray under a widget point, from the near to the far plane.
    // False when the camera cannot be inverted (empty viewport).
    bool rayAt(const QPointF& logical, osg::Vec3d& nearPoint, osg::Vec3d& farPoint) const;
    // Size of the GL viewport in device pixels.
    QSize deviceSize() const;
    // How many GL contexts this widget has rendered with (a floated dock or a
    // reparented widget gets a new one); for tests.
    int contextGeneration() const { return m_contextGeneration; }
    // Frames rendered so far (paintGL calls that ran viewer->frame()).
    quint64 framesRendered() const { return m_framesRendered; }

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
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;

    osgViewer::GraphicsWindowEmbedded* graphicsWindow() const { return m_window.get(); }
    qreal pixelRatio() const;
    // The viewer's event queue gets the event (device pixels) and, when the
    // viewer has a manipulator or handlers to react, a frame is scheduled.
    void forwardMouse(QMouseEvent* event, int kind);

private:
    // GL objects of the context that is going away (reparenting, floating a
    // dock, destruction) are deleted while it is still current, and OSG's
    // state cache is reset so the next context starts from scratch.
    void releaseContextResources();
    void replaceState();
    void syncViewport();

    osg::ref_ptr<osgViewer::Viewer> m_viewer;
    osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> m_window;
    osg::ref_ptr<osg::Group> m_root;
    bool m_measurePaint = false;
    double m_lastPaintMs = 0.0;
    int m_contextGeneration = 0;
    quint64 m_framesRendered = 0;
    bool m_needsStateReset = false;
    QMetaObject::Connection m_contextConnection;
};

}  // namespace kinema
