#pragma once

// What the Control Space view tests share: the view shown in a real window
// at the size their pixel distances assume, waits for a drawn frame, and the
// screenshots they save.

#include <views/controlspaceview.h>

#include <QImage>
#include <QPainter>
#include <QTest>
#include <QWidget>

namespace kinema::test {

// Until the view has drawn a frame after this call: what it shows (and
// projects) is then the document's current state.
inline void settle(ControlSpaceView& view)
{
    const quint64 frames = view.framesRendered();
    view.requestRedraw();
    QTRY_VERIFY(view.framesRendered() > frames);
}

// Shows `view` at 960 x 640, the size the tests' clearances in pixels are
// chosen for, and waits for its first frame.
inline void showControlSpace(ControlSpaceView& view)
{
    view.resize(960, 640);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    settle(view);
}

// The GL content, then the widgets over it (tool bar, labels, chooser): the
// framebuffer alone lacks them.
inline QImage screenshot(ControlSpaceView& view)
{
    QImage image = view.grabFramebuffer();
    QPainter painter(&image);
    for (QWidget* child : view.findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
        if (child->isVisible())
            child->render(&painter, child->pos());
    return image;
}

}  // namespace kinema::test
