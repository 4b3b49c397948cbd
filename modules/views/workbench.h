#pragma once

#include <document/document.h>
#include <editing/gesture.h>
#include <editing/techniqueregistry.h>
#include <views/viewsexport.h>

#include <QObject>

namespace kinema {

// What the views and panels of one session share: the document and the
// techniques. One per session, owned by the application and handed to each
// window; never a global.
//
// Views report gestures here (runGesture); the registry hands each to the
// technique that claims its kind. A view disables a tool whose gesture no
// technique takes (handlesGesture).
class KINEMA_VIEWS_EXPORT Workbench : public QObject {
    Q_OBJECT
public:
    Workbench(Document& document, TechniqueRegistry& registry, QObject* parent = nullptr)
        : QObject(parent), m_document(document), m_registry(registry)
    {
    }
    Document& document() const { return m_document; }
    TechniqueRegistry& registry() const { return m_registry; }

    bool handlesGesture(GestureKind kind) const { return m_registry.handlesGesture(kind); }
    RunResult runGesture(const Gesture& gesture) { return m_registry.runGesture(m_document, gesture); }
    // Sends gestures of `kind` to technique `id` (when it claims them).
    bool routeGesture(GestureKind kind, const QString& id)
    {
        if (!m_registry.routeGesture(kind, id))
            return false;
        emit gestureRoutesChanged();
        return true;
    }
    // Techniques came or went, or a route changed: tools re-check
    // handlesGesture(). Whoever changes the registry's techniques emits it.
    void notifyTechniquesChanged() { emit gestureRoutesChanged(); }

signals:
    void gestureRoutesChanged();
    // A technique's operation ran from the GUI (for the status bar).
    void operationFailed(const QString& message);

private:
    Document& m_document;
    TechniqueRegistry& m_registry;
};

}  // namespace kinema
