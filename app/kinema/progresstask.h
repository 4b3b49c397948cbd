#pragma once

#include <QCoreApplication>
#include <QString>

#include <functional>

class QWidget;

namespace kinema {

// Runs long work (reading a large clip, extracting key poses) off the GUI
// thread behind a cancellable, application-modal QProgressDialog, and returns
// when the work is done. The GUI keeps painting meanwhile; the dialog only
// appears when the work takes longer than a moment.
//
// `work` runs on a worker thread and reports through the callback it is
// given: a fraction in [0, 1] (negative: unknown); the callback returns false
// once the user has cancelled, and the work should then stop soon. `work`
// must not touch widgets or the document.
class ProgressTask {
    Q_DECLARE_TR_FUNCTIONS(ProgressTask)

public:
    using Report = std::function<bool(double)>;

    ProgressTask(QWidget* parent, QString label);

    // True when `work` ran to its end without the user cancelling. An
    // exception `work` throws is rethrown here, on the calling thread.
    bool run(const std::function<void(const Report&)>& work);
    bool wasCancelled() const { return m_cancelled; }

private:
    QWidget* m_parent;
    QString m_label;
    bool m_cancelled = false;
};

}  // namespace kinema
