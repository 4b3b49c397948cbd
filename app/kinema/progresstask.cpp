#include "progresstask.h"

#include <runtime/parallel.h>

#include <QEventLoop>
#include <QProgressDialog>
#include <QTimer>

#include <algorithm>
#include <atomic>

namespace kinema {

namespace {
constexpr int kSteps = 1000;
constexpr int kPollMs = 50;
constexpr int kShowAfterMs = 500;
}  // namespace

ProgressTask::ProgressTask(QWidget* parent, QString label) : m_parent(parent), m_label(std::move(label)) {}

bool ProgressTask::run(const std::function<void(const Report&)>& work)
{
    std::atomic<double> fraction{-1.0};
    std::atomic<bool> cancel{false};

    QProgressDialog dialog(m_label, tr("Cancel"), 0, kSteps, m_parent);
    dialog.setObjectName(QStringLiteral("progressDialog"));
    dialog.setWindowTitle(tr("Kinema"));
    // Application-modal: every window shares the document the work will change.
    dialog.setWindowModality(Qt::ApplicationModal);
    dialog.setMinimumDuration(kShowAfterMs);
    dialog.setAutoClose(false);
    dialog.setAutoReset(false);
    dialog.setValue(0);
    QObject::connect(&dialog, &QProgressDialog::canceled, &dialog, [&cancel] { cancel = true; });

    runtime::BackgroundJob job([&] {
        work([&](double f) {
            fraction = f;
            return !cancel.load();
        });
    });

    QEventLoop loop;
    QTimer poll;
    poll.setInterval(kPollMs);
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (job.finished()) {
            loop.quit();
            return;
        }
        // cancel() (Escape, or a caller) sets wasCanceled without the signal.
        if (dialog.wasCanceled())
            cancel = true;
        const double f = fraction;
        if (f < 0.0) {
            if (dialog.maximum() != 0)
                dialog.setRange(0, 0);  // busy indicator
        } else {
            if (dialog.maximum() == 0)
                dialog.setRange(0, kSteps);
            dialog.setValue(static_cast<int>(std::clamp(f, 0.0, 1.0) * (kSteps - 1)));
        }
    });
    poll.start();

    loop.exec();
    dialog.reset();
    m_cancelled = cancel;
    job.wait();  // rethrows what the work threw
    return !m_cancelled;
}

}  // namespace kinema
