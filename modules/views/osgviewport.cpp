#include "osgviewport.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <osg/GLObjects>
#include <osg/Viewport>
#include <osgGA/EventQueue>
#include <osgGA/GUIEventAdapter>
#include <osgUtil/IntersectionVisitor>

#include <cmath>

namespace kinema {

namespace {

enum MouseKind { kPress, kRelease, kMove, kDoubleClick };

unsigned osgButton(Qt::MouseButton button)
{
    switch (button) {
    case Qt::LeftButton:
        return 1;
    case Qt::MiddleButton:
        return 2;
    case Qt::RightButton:
        return 3;
    default:
        return 0;
    }
}

int osgKey(const QKeyEvent* event)
{
    using K = osgGA::GUIEventAdapter::KeySymbol;
    switch (event->key()) {
    case Qt::Key_Escape:
        return K::KEY_Escape;
    case Qt::Key_Space:
        return K::KEY_Space;
    case Qt::Key_Left:
        return K::KEY_Left;
    case Qt::Key_Right:
        return K::KEY_Right;
    case Qt::Key_Up:
        return K::KEY_Up;
    case Qt::Key_Down:
        return K::KEY_Down;
    case Qt::Key_Home:
        return K::KEY_Home;
    case Qt::Key_End:
        return K::KEY_End;
    case Qt::Key_Return:
    case Qt::Key_Enter:
        return K::KEY_Return;
    case Qt::Key_Shift:
        return K::KEY_Shift_L;
    case Qt::Key_Control:
        return K::KEY_Control_L;
    case Qt::Key_Alt:
        return K::KEY_Alt_L;
    default:
        break;
    }
    const QString text = event->text();
    return text.size() == 1 && text.at(0).unicode() < 128 ? text.at(0).unicode() : 0;
}

void applyModifiers(osgGA::EventQueue* queue, Qt::KeyboardModifiers modifiers)
{
    using M = osgGA::GUIEventAdapter::ModKeyMask;
    unsigned mask = 0;
    if (modifiers & Qt::ShiftModifier)
        mask |= M::MODKEY_SHIFT;
    if (modifiers & Qt::ControlModifier)
        mask |= M::MODKEY_CTRL;
    if (modifiers & Qt::AltModifier)
        mask |= M::MODKEY_ALT;
    queue->getCurrentEventState()->setModKeyMask(mask);
}

}  // namespace

OsgViewport::OsgViewport(QWidget* parent) : QOpenGLWidget(parent)
{
    // OSG here is a GL2 build: a Core profile context renders nothing.
    QSurfaceFormat surface = format();
    surface.setRenderableType(QSurfaceFormat::OpenGL);
    surface.setProfile(QSurfaceFormat::CompatibilityProfile);
    surface.setDepthBufferSize(24);
    surface.setStencilBufferSize(8);
    setFormat(surface);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(64, 48);

    const qreal dpr = pixelRatio();
    const int w = std::max(1, int(std::lround(width() * dpr)));
    const int h = std::max(1, int(std::lround(height() * dpr)));
    m_window = new osgViewer::GraphicsWindowEmbedded(0, 0, w, h);
    // The embedded window's event queue takes Qt's convention (y down) so
    // mouse positions go in as they come, only scaled to device pixels.
    m_window->getEventQueue()->getCurrentEventState()->setMouseYOrientation(
        osgGA::GUIEventAdapter::Y_INCREASING_DOWNWARDS);

    m_root = new osg::Group;
    m_viewer = new osgViewer::Viewer;
    m_viewer->setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
    // Escape must not end the viewer: the widget lives as long as its window.
    m_viewer->setKeyEventSetsDone(0);
    m_viewer->setQuitEventSetsDone(false);
    m_viewer->setReleaseContextAtEndOfFrameHint(false);
    osg::Camera* camera = m_viewer->getCamera();
    camera->setGraphicsContext(m_window.get());
    camera->setViewport(new osg::Viewport(0, 0, w, h));
    camera->setProjectionMatrixAsPerspective(30.0, double(w) / double(h), 0.1, 1000.0);
    camera->setClearColor(osg::Vec4(0.13f, 0.14f, 0.16f, 1.0f));
    m_viewer->setSceneData(m_root.get());
    // Not realized here: realizing initialises OSG's GL extension table, which
    // needs a current context (initializeGL / the first paintGL).
}

OsgViewport::~OsgViewport()
{
    // ~QOpenGLWidget emits aboutToBeDestroyed after this object's members are
    // gone: release while we still exist, and never from that signal.
    disconnect(m_contextConnection);
    if (context()) {
        makeCurrent();
        releaseContextResources();
        // The viewer's destructor may still touch GL (render stages): let it
        // run while the context is current.
        m_viewer = nullptr;
        m_window = nullptr;
        doneCurrent();
    }
}

qreal OsgViewport::pixelRatio() const
{
    return devicePixelRatioF();
}

QSize OsgViewport::deviceSize() const
{
    const qreal dpr = pixelRatio();
    return QSize(std::max(1, int(std::lround(width() * dpr))), std::max(1, int(std::lround(height() * dpr))));
}

void OsgViewport::requestRedraw()
{
    update();  // QWidget::update coalesces: many requests, one paintGL
}

void OsgViewport::initializeGL()
{
    ++m_contextGeneration;
    // A reparented QOpenGLWidget whose new top-level does not share contexts
    // (a dock floated out of its window) destroys its context and makes a new
    // one (initializeGL runs again); every GL name OSG cached belongs to the
    // old one. Slots of aboutToBeDestroyed may make it current to clean up.
    disconnect(m_contextConnection);
    m_contextConnection = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        makeCurrent();
        releaseContextResources();
        doneCurrent();
    });
    if (m_needsStateReset)
        replaceState();
    if (!m_viewer->isRealized())
        m_viewer->realize();
    syncViewport();
}

void OsgViewport::releaseContextResources()
{
    if (!m_window || !m_window->getState())
        return;
    osg::State* state = m_window->getState();
    const unsigned contextId = state->getContextID();
    // What GraphicsContext::close() does, without closing the window: hand
    // every per-context object of the scene (VBOs, textures, programs) and of
    // the render stages back, then delete the names while the context lives.
    for (osg::Camera* camera : m_window->getCameras())
        camera->releaseGLObjects(state);
    if (m_root)
        m_root->releaseGLObjects(state);
    state->releaseGLObjects();
    osg::deleteAllGLObjects(contextId);
    osg::flushAllDeletedGLObjects(contextId);
    osg::discardAllGLObjects(contextId);
    m_needsStateReset = true;
}

void OsgViewport::replaceState()
{
    // A new context starts from GL defaults with no objects: give OSG a new
    // State (no stale cache of bound buffers, programs or modes) under a new
    // context id (no per-context object of the old one is mistaken for a live
    // one). The renderer picks the window's state up again every frame.
    osg::State* old = m_window->getState();
    const unsigned oldId = old ? old->getContextID() : ~0u;
    osg::ref_ptr<osg::State> state = new osg::State;
    state->setGraphicsContext(m_window.get());
    state->setContextID(osg::GraphicsContext::createNewContextID());
    m_window->setState(state.get());
    if (oldId != ~0u)
        osg::GraphicsContext::decrementContextIDUsageCount(oldId);
    m_needsStateReset = false;
}

void OsgViewport::syncViewport()
{
    if (!m_window)
        return;
    const QSize size = deviceSize();
    m_window->resized(0, 0, size.width(), size.height());
    m_window->getEventQueue()->windowResize(0, 0, size.width(), size.height());
    osg::Camera* camera = m_viewer->getCamera();
    camera->setViewport(0, 0, size.width(), size.height());
    double fovy = 30.0, aspect = 1.0, zNear = 0.1, zFar = 1000.0;
    if (camera->getProjectionMatrixAsPerspective(fovy, aspect, zNear, zFar))
        camera->setProjectionMatrixAsPerspective(fovy, double(size.width()) / size.height(), zNear, zFar);
}

void OsgViewport::resizeGL(int, int)
{
    // Qt passes logical pixels; the GL viewport is in device pixels.
    syncViewport();
    requestRedraw();
}

void OsgViewport::paintGL()
{
    if (!m_viewer || !m_window)
        return;
    // QOpenGLWidget renders into its own framebuffer object, which is not 0
    // and changes on resize: OSG binds it wherever it would bind "the window".
    m_window->setDefaultFboId(defaultFramebufferObject());
    if (m_viewer->getCamera()->getViewport()->width() != deviceSize().width() ||
        m_viewer->getCamera()->getViewport()->height() != deviceSize().height())
        syncViewport();

    QElapsedTimer timer;
    timer.start();
    m_viewer->frame();
    if (m_measurePaint)
        context()->functions()->glFinish();
    m_lastPaintMs = timer.nsecsElapsed() / 1e6;
    ++m_framesRendered;
    emit frameRendered();
    // A manipulator that animates (a thrown orbit) asks for more frames.
    if (m_viewer->getRequestContinousUpdate() || m_viewer->getRequestRedraw())
        requestRedraw();
}

osg::Vec2d OsgViewport::windowCoordinates(const QPointF& logical, qreal devicePixelRatio, int deviceHeight)
{
    // Pixel centres: logical (x, y) covers device [x * dpr, (x + 1) * dpr);
    // OSG's window origin is the bottom-left corner.
    return osg::Vec2d(logical.x() * devicePixelRatio, deviceHeight - logical.y() * devicePixelRatio);
}

osgUtil::LineSegmentIntersector::Intersections OsgViewport::pick(const QPoint& position, unsigned mask)
{
    if (!m_viewer)
        return {};
    const osg::Vec2d w = windowCoordinates(QPointF(position) + QPointF(0.5, 0.5), pixelRatio(), deviceSize().height());
    osg::ref_ptr<osgUtil::LineSegmentIntersector> intersector =
        new osgUtil::LineSegmentIntersector(osgUtil::Intersector::WINDOW, w.x(), w.y());
    osgUtil::IntersectionVisitor visitor(intersector.get());
    visitor.setTraversalMask(mask);
    m_viewer->getCamera()->accept(visitor);
    return intersector->getIntersections();
}

QPointF OsgViewport::projectToWidget(const osg::Vec3d& world, bool* visible) const
{
    const osg::Camera* camera = m_viewer->getCamera();
    const QSize size = deviceSize();
    const osg::Matrixd viewProjection = camera->getViewMatrix() * camera->getProjectionMatrix();
    const osg::Vec4d clip = osg::Vec4d(world, 1.0) * viewProjection;
    if (std::abs(clip.w()) < 1e-12) {
        if (visible)
            *visible = false;
        return {};
    }
    const osg::Vec3d ndc(clip.x() / clip.w(), clip.y() / clip.w(), clip.z() / clip.w());
    if (visible)
        *visible = clip.w() > 0.0 && std::abs(ndc.x()) <= 1.0 && std::abs(ndc.y()) <= 1.0;
    const double dx = (ndc.x() * 0.5 + 0.5) * size.width();
    const double dy = (ndc.y() * 0.5 + 0.5) * size.height();
    const qreal dpr = pixelRatio();
    return QPointF(dx / dpr, (size.height() - dy) / dpr);
}

bool OsgViewport::rayAt(const QPointF& logical, osg::Vec3d& nearPoint, osg::Vec3d& farPoint) const
{
    const osg::Camera* camera = m_viewer->getCamera();
    const QSize size = deviceSize();
    const osg::Vec2d w = windowCoordinates(logical, pixelRatio(), size.height());
    osg::Matrixd inverse;
    if (!inverse.invert(camera->getViewMatrix() * camera->getProjectionMatrix()))
        return false;
    const double x = 2.0 * w.x() / size.width() - 1.0;
    const double y = 2.0 * w.y() / size.height() - 1.0;
    nearPoint = osg::Vec3d(x, y, -1.0) * inverse;
    farPoint = osg::Vec3d(x, y, 1.0) * inverse;
    return true;
}

void OsgViewport::forwardMouse(QMouseEvent* event, int kind)
{
    if (!m_window)
        return;
    osgGA::EventQueue* queue = m_window->getEventQueue();
    applyModifiers(queue, event->modifiers());
    const qreal dpr = pixelRatio();
    const float x = float(event->position().x() * dpr);
    const float y = float(event->position().y() * dpr);
    switch (kind) {
    case kPress:
        queue->mouseButtonPress(x, y, osgButton(event->button()));
        break;
    case kRelease:
        queue->mouseButtonRelease(x, y, osgButton(event->button()));
        break;
    case kDoubleClick:
        queue->mouseDoubleButtonPress(x, y, osgButton(event->button()));
        break;
    default:
        queue->mouseMotion(x, y);
        break;
    }
    if (m_viewer->getCameraManipulator() || !m_viewer->getEventHandlers().empty())
        requestRedraw();
}

void OsgViewport::mousePressEvent(QMouseEvent* event)
{
    forwardMouse(event, kPress);
}

void OsgViewport::mouseReleaseEvent(QMouseEvent* event)
{
    forwardMouse(event, kRelease);
}

void OsgViewport::mouseMoveEvent(QMouseEvent* event)
{
    forwardMouse(event, kMove);
}

void OsgViewport::mouseDoubleClickEvent(QMouseEvent* event)
{
    forwardMouse(event, kDoubleClick);
}

void OsgViewport::wheelEvent(QWheelEvent* event)
{
    if (!m_window)
        return;
    osgGA::EventQueue* queue = m_window->getEventQueue();
    applyModifiers(queue, event->modifiers());
    const int delta = event->angleDelta().y();
    if (delta != 0)
        queue->mouseScroll(delta > 0 ? osgGA::GUIEventAdapter::SCROLL_UP : osgGA::GUIEventAdapter::SCROLL_DOWN);
    if (m_viewer->getCameraManipulator() || !m_viewer->getEventHandlers().empty())
        requestRedraw();
    event->accept();
}

void OsgViewport::keyPressEvent(QKeyEvent* event)
{
    if (!m_window)
        return;
    if (const int key = osgKey(event)) {
        applyModifiers(m_window->getEventQueue(), event->modifiers());
        m_window->getEventQueue()->keyPress(key);
        if (m_viewer->getCameraManipulator() || !m_viewer->getEventHandlers().empty())
            requestRedraw();
    }
    QOpenGLWidget::keyPressEvent(event);
}

void OsgViewport::keyReleaseEvent(QKeyEvent* event)
{
    if (!m_window)
        return;
    if (const int key = osgKey(event)) {
        applyModifiers(m_window->getEventQueue(), event->modifiers());
        m_window->getEventQueue()->keyRelease(key);
    }
    QOpenGLWidget::keyReleaseEvent(event);
}

}  // namespace kinema
