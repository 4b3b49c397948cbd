// OsgViewport under a real X display (Xvfb): rendering, picking, redraw on
// demand and surviving a new GL context (reparenting, floating a dock).
//
// The whole file runs at device pixel ratio 2 (QT_SCALE_FACTOR, set in main
// unless the caller chose one): a viewport that forgets the ratio renders a
// quarter of the framebuffer and picks the wrong object, so these tests fail.

#include <views/osgviewport.h>

#include "gltestsupport.h"

#include <testpaths.h>

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QMainWindow>
#include <QTest>
#include <QVBoxLayout>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Image>
#include <osg/Texture2D>

#include <memory>

using namespace kinema;

namespace {

// A 2 x 2 quad in the XZ plane centred at `centre`, facing -Y; textured with
// a one-colour image so a texture object is part of what must survive a new
// context.
osg::ref_ptr<osg::Geode> makeQuad(const osg::Vec3& centre, const osg::Vec4ub& colour, const std::string& name)
{
    osg::ref_ptr<osg::Geometry> quad = new osg::Geometry;
    quad->setUseDisplayList(false);
    quad->setUseVertexBufferObjects(true);
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    v->push_back(centre + osg::Vec3(-1, 0, -1));
    v->push_back(centre + osg::Vec3(1, 0, -1));
    v->push_back(centre + osg::Vec3(1, 0, 1));
    v->push_back(centre + osg::Vec3(-1, 0, 1));
    quad->setVertexArray(v.get());
    osg::ref_ptr<osg::Vec2Array> t = new osg::Vec2Array;
    t->push_back({0, 0});
    t->push_back({1, 0});
    t->push_back({1, 1});
    t->push_back({0, 1});
    quad->setTexCoordArray(0, t.get());
    osg::ref_ptr<osg::Vec4Array> white = new osg::Vec4Array;
    white->push_back(osg::Vec4(1, 1, 1, 1));
    quad->setColorArray(white.get(), osg::Array::BIND_OVERALL);
    quad->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_FAN, 0, 4));

    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    for (int i = 0; i < 16; ++i)
        reinterpret_cast<osg::Vec4ub*>(image->data())[i] = colour;
    osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image.get());
    texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
    texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);

    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->setName(name);
    geode->addDrawable(quad.get());
    geode->getOrCreateStateSet()->setTextureAttributeAndModes(0, texture.get());
    geode->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    return geode;
}

void lookAtOrigin(OsgViewport& viewport)
{
    viewport.viewer()->getCamera()->setViewMatrixAsLookAt(osg::Vec3(0, -10, 0), osg::Vec3(0, 0, 0), osg::Vec3(0, 0, 1));
    viewport.viewer()->getCamera()->setClearColor(osg::Vec4(0, 0, 1, 1));
}

bool isColour(QRgb pixel, int r, int g, int b)
{
    return std::abs(qRed(pixel) - r) < 24 && std::abs(qGreen(pixel) - g) < 24 && std::abs(qBlue(pixel) - b) < 24;
}

// The pixel of a grabbed (device pixel) framebuffer under a logical point.
QRgb pixelAt(const QImage& image, const QPointF& logical, qreal dpr)
{
    return image.pixel(int(logical.x() * dpr), int(logical.y() * dpr));
}

void saveArtifact(const QImage& image, const QString& name)
{
    const QString dir = kinema::test::artifactsDir();
    QDir().mkpath(dir);
    image.save(dir + QStringLiteral("/osgviewport_") + name + QStringLiteral(".png"));
}

}  // namespace

class TestOsgViewport : public QObject {
    Q_OBJECT
private slots:
    void windowCoordinates_data();
    void windowCoordinates();
    void rendersKnownScene();
    void pickReturnsNodeUnderPoint();
    void pickRespectsMask();
    void projectAndRayAgree();
    void drawsOnDemandOnly();
    void reparentedViewportStillRenders();
    void floatedDockStillRenders();
    void destroysCleanly();
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
};

void TestOsgViewport::windowCoordinates_data()
{
    QTest::addColumn<QPointF>("logical");
    QTest::addColumn<double>("dpr");
    QTest::addColumn<int>("deviceHeight");
    QTest::addColumn<QPointF>("expected");
    QTest::newRow("top-left dpr1") << QPointF(0, 0) << 1.0 << 600 << QPointF(0, 600);
    QTest::newRow("bottom dpr1") << QPointF(10, 600) << 1.0 << 600 << QPointF(10, 0);
    QTest::newRow("dpr2") << QPointF(100, 50) << 2.0 << 800 << QPointF(200, 700);
    QTest::newRow("dpr1.5") << QPointF(20, 40) << 1.5 << 300 << QPointF(30, 240);
}

void TestOsgViewport::windowCoordinates()
{
    QFETCH(QPointF, logical);
    QFETCH(double, dpr);
    QFETCH(int, deviceHeight);
    QFETCH(QPointF, expected);
    const osg::Vec2d w = OsgViewport::windowCoordinates(logical, dpr, deviceHeight);
    QCOMPARE(w.x(), expected.x());
    QCOMPARE(w.y(), expected.y());
}

void TestOsgViewport::rendersKnownScene()
{
    OsgViewport viewport;
    viewport.resize(320, 240);
    viewport.sceneRoot()->addChild(makeQuad(osg::Vec3(0, 0, 0), osg::Vec4ub(255, 0, 0, 255), "red").get());
    lookAtOrigin(viewport);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    const qreal dpr = viewport.devicePixelRatioF();
    QCOMPARE(viewport.deviceSize(), QSize(int(320 * dpr), int(240 * dpr)));

    const QImage image = viewport.grabFramebuffer();
    saveArtifact(image, QStringLiteral("known_scene"));
    QCOMPARE(image.size(), viewport.deviceSize());
    // The quad is centred: red in the middle of the whole framebuffer (not of
    // its lower-left quarter), the clear colour in the corners.
    QVERIFY2(isColour(pixelAt(image, {160, 120}, dpr), 255, 0, 0), "centre is not the quad's red");
    QVERIFY(isColour(pixelAt(image, {5, 5}, dpr), 0, 0, 255));
    QVERIFY(isColour(pixelAt(image, {315, 235}, dpr), 0, 0, 255));
    // The quad's projected corner agrees with what was drawn.
    const QPointF corner = viewport.projectToWidget(osg::Vec3d(1, 0, 1));
    QVERIFY(isColour(pixelAt(image, corner + QPointF(-3, 3), dpr), 255, 0, 0));
    QVERIFY(isColour(pixelAt(image, corner + QPointF(3, -3), dpr), 0, 0, 255));
}

void TestOsgViewport::pickReturnsNodeUnderPoint()
{
    OsgViewport viewport;
    viewport.resize(400, 300);
    viewport.sceneRoot()->addChild(makeQuad(osg::Vec3(-2, 0, 0), osg::Vec4ub(255, 0, 0, 255), "left").get());
    viewport.sceneRoot()->addChild(makeQuad(osg::Vec3(2, 0, 0), osg::Vec4ub(0, 255, 0, 255), "right").get());
    // A nearer quad in front of the right one: picking returns it first.
    viewport.sceneRoot()->addChild(makeQuad(osg::Vec3(2.5, -2, 0.5), osg::Vec4ub(255, 255, 0, 255), "front").get());
    lookAtOrigin(viewport);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    viewport.grabFramebuffer();

    auto nearestName = [&](const QPointF& at) -> std::string {
        const auto hits = viewport.pick(at.toPoint());
        if (hits.empty())
            return {};
        for (osg::Node* node : hits.begin()->nodePath)
            if (!node->getName().empty())
                return node->getName();
        return "?";
    };
    QCOMPARE(nearestName(viewport.projectToWidget(osg::Vec3d(-2, 0, 0))), std::string("left"));
    QCOMPARE(nearestName(viewport.projectToWidget(osg::Vec3d(1.3, 0, -0.8))), std::string("right"));
    QCOMPARE(nearestName(viewport.projectToWidget(osg::Vec3d(2.5, -2, 0.5))), std::string("front"));
    QCOMPARE(nearestName(QPointF(5, 5)), std::string());
    // Hits come nearest first: behind "front" lies "right".
    const auto hits = viewport.pick(viewport.projectToWidget(osg::Vec3d(2.2, -2, 0.2)).toPoint());
    QCOMPARE(int(hits.size()), 2);
    QVERIFY(hits.begin()->ratio < std::next(hits.begin())->ratio);
}

void TestOsgViewport::pickRespectsMask()
{
    OsgViewport viewport;
    viewport.resize(200, 200);
    osg::ref_ptr<osg::Geode> quad = makeQuad(osg::Vec3(0, 0, 0), osg::Vec4ub(255, 0, 0, 255), "masked");
    quad->setNodeMask(0x2);
    viewport.sceneRoot()->addChild(quad.get());
    lookAtOrigin(viewport);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    const QPoint centre(100, 100);
    QCOMPARE(int(viewport.pick(centre, 0x2).size()), 1);
    QCOMPARE(int(viewport.pick(centre, 0x1).size()), 0);
}

void TestOsgViewport::projectAndRayAgree()
{
    OsgViewport viewport;
    viewport.resize(300, 200);
    lookAtOrigin(viewport);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    const osg::Vec3d point(1.0, 2.0, -0.5);
    bool visible = false;
    const QPointF at = viewport.projectToWidget(point, &visible);
    QVERIFY(visible);
    osg::Vec3d nearPoint, farPoint;
    QVERIFY(viewport.rayAt(at, nearPoint, farPoint));
    // The point lies on the ray through its own projection.
    osg::Vec3d direction = farPoint - nearPoint;
    direction.normalize();
    const osg::Vec3d offset = point - nearPoint;
    const double distance = (offset - direction * (offset * direction)).length();
    QVERIFY2(distance < 1e-3, qPrintable(QString::number(distance)));
    bool behind = true;
    viewport.projectToWidget(osg::Vec3d(0, -20, 0), &behind);
    QVERIFY(!behind);
}

void TestOsgViewport::drawsOnDemandOnly()
{
    OsgViewport viewport;
    viewport.resize(200, 150);
    lookAtOrigin(viewport);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    QTRY_VERIFY(viewport.framesRendered() > 0);
    QTest::qWait(100);
    const quint64 idle = viewport.framesRendered();
    QTest::qWait(300);
    QCOMPARE(viewport.framesRendered(), idle);  // nothing renders while idle
    for (int i = 0; i < 5; ++i)
        viewport.requestRedraw();
    QTRY_VERIFY(viewport.framesRendered() > idle);
    QTest::qWait(100);
    QCOMPARE(viewport.framesRendered(), idle + 1);  // five requests, one frame
}

void TestOsgViewport::reparentedViewportStillRenders()
{
    auto first = std::make_unique<QWidget>();
    first->resize(300, 220);
    auto* layout = new QVBoxLayout(first.get());
    auto* viewport = new OsgViewport;
    layout->addWidget(viewport);
    viewport->sceneRoot()->addChild(makeQuad(osg::Vec3(0, 0, 0), osg::Vec4ub(255, 0, 0, 255), "red").get());
    lookAtOrigin(*viewport);
    first->show();
    QVERIFY(QTest::qWaitForWindowExposed(first.get()));
    const qreal dpr = viewport->devicePixelRatioF();
    QImage image = viewport->grabFramebuffer();
    const QPointF centre(viewport->width() / 2.0, viewport->height() / 2.0);
    QVERIFY(isColour(pixelAt(image, centre, dpr), 255, 0, 0));
    const int generation = viewport->contextGeneration();

    // Into another top-level: Qt gives the widget a new context (unless the
    // application shares contexts), which must render the same scene.
    QWidget second;
    second.resize(340, 260);
    auto* secondLayout = new QVBoxLayout(&second);
    secondLayout->addWidget(viewport);
    second.show();
    QVERIFY(QTest::qWaitForWindowExposed(&second));
    first.reset();  // the old window goes; the viewport lives on in the new one
    image = viewport->grabFramebuffer();
    saveArtifact(image, QStringLiteral("reparented"));
    if (!QCoreApplication::testAttribute(Qt::AA_ShareOpenGLContexts))
        QVERIFY(viewport->contextGeneration() > generation);
    const QPointF newCentre(viewport->width() / 2.0, viewport->height() / 2.0);
    QVERIFY2(isColour(pixelAt(image, newCentre, dpr), 255, 0, 0), "the reparented viewport lost its scene");
    QVERIFY(isColour(pixelAt(image, {3, 3}, dpr), 0, 0, 255));
}

void TestOsgViewport::floatedDockStillRenders()
{
    QMainWindow window;
    window.resize(500, 400);
    window.setCentralWidget(new QWidget);
    auto* dock = new QDockWidget(QStringLiteral("3D"), &window);
    auto* viewport = new OsgViewport;
    viewport->sceneRoot()->addChild(makeQuad(osg::Vec3(0, 0, 0), osg::Vec4ub(0, 255, 0, 255), "green").get());
    lookAtOrigin(*viewport);
    dock->setWidget(viewport);
    window.addDockWidget(Qt::LeftDockWidgetArea, dock);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const qreal dpr = viewport->devicePixelRatioF();
    QImage image = viewport->grabFramebuffer();
    QVERIFY(isColour(pixelAt(image, QPointF(viewport->width() / 2.0, viewport->height() / 2.0), dpr), 0, 255, 0));

    const int generation = viewport->contextGeneration();
    dock->setFloating(true);
    dock->resize(360, 300);
    QVERIFY(QTest::qWaitForWindowExposed(dock));
    QTRY_VERIFY(viewport->isVisible());
    image = viewport->grabFramebuffer();
    if (!QCoreApplication::testAttribute(Qt::AA_ShareOpenGLContexts))
        QVERIFY(viewport->contextGeneration() > generation);  // floating made a new context
    saveArtifact(image, QStringLiteral("floated_dock"));
    QVERIFY2(isColour(pixelAt(image, QPointF(viewport->width() / 2.0, viewport->height() / 2.0), dpr), 0, 255, 0),
             "the floated viewport lost its scene");

    dock->setFloating(false);  // and back in
    QTest::qWait(50);
    image = viewport->grabFramebuffer();
    QVERIFY(isColour(pixelAt(image, QPointF(viewport->width() / 2.0, viewport->height() / 2.0), dpr), 0, 255, 0));
}

void TestOsgViewport::destroysCleanly()
{
    // Create, render and destroy repeatedly (shown and never shown): GL
    // objects are released while the context is current; the sanitizer build
    // turns a use-after-free or leak here into a failure.
    for (int i = 0; i < 3; ++i) {
        auto viewport = std::make_unique<OsgViewport>();
        viewport->resize(120, 90);
        viewport->sceneRoot()->addChild(makeQuad(osg::Vec3(0, 0, 0), osg::Vec4ub(255, 0, 0, 255), "q").get());
        lookAtOrigin(*viewport);
        if (i != 1) {
            viewport->show();
            QVERIFY(QTest::qWaitForWindowExposed(viewport.get()));
            const QImage image = viewport->grabFramebuffer();
            QVERIFY(isColour(pixelAt(image, {60, 45}, viewport->devicePixelRatioF()), 255, 0, 0));
        }
    }
}

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("QT_SCALE_FACTOR"))
        qputenv("QT_SCALE_FACTOR", "2");
    QApplication app(argc, argv);
    TestOsgViewport test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_osgviewport.moc"
