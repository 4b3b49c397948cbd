// ProgressTask: work off the GUI thread, a dialog that cancels it, errors
// carried back to the caller.

#include "apptestsupport.h"
#include "gltestsupport.h"

#include <progresstask.h>

#include <QProgressDialog>
#include <QPushButton>

#include <atomic>
#include <thread>

using namespace kinema;
using namespace kinema::test;

class TestProgressTask : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void runsOffTheGuiThread();
    void cancelStopsTheWork();
    void rethrowsOnTheCallingThread();
};

void TestProgressTask::runsOffTheGuiThread()
{
    std::thread::id worker;
    double last = 0.0;
    ProgressTask task(nullptr, QStringLiteral("Working"));
    const bool finished = task.run([&](const ProgressTask::Report& report) {
        worker = std::this_thread::get_id();
        for (int i = 0; i <= 10; ++i) {
            last = i / 10.0;
            if (!report(last))
                return;
        }
    });
    QVERIFY(finished);
    QVERIFY(!task.wasCancelled());
    QCOMPARE(last, 1.0);
    QVERIFY(worker != std::this_thread::get_id());
}

void TestProgressTask::cancelStopsTheWork()
{
    // The dialog appears once the work has run a while; pressing its Cancel
    // button makes the next report return false.
    ModalAnswer cancel(QStringLiteral("progressDialog"), [](QWidget* w) {
        QVERIFY(qobject_cast<QProgressDialog*>(w));
        auto* button = w->findChild<QPushButton*>();
        QVERIFY(button);
        button->click();
    });
    std::atomic<int> steps{0};
    ProgressTask task(nullptr, QStringLiteral("Endless"));
    const bool finished = task.run([&](const ProgressTask::Report& report) {
        // Bounded, so a broken cancel fails the test instead of hanging it.
        for (int i = 0; i < 3000; ++i) {
            ++steps;
            if (!report(i / 3000.0))
                return;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    });
    QVERIFY(cancel.answered());
    QVERIFY(!finished);
    QVERIFY(task.wasCancelled());
    QVERIFY(steps < 3000);
}

void TestProgressTask::rethrowsOnTheCallingThread()
{
    ProgressTask task(nullptr, QStringLiteral("Failing"));
    bool caught = false;
    try {
        task.run([](const ProgressTask::Report&) { throw std::runtime_error("disk on fire"); });
    } catch (const std::runtime_error& e) {
        caught = QString::fromLatin1(e.what()) == QLatin1String("disk on fire");
    }
    QVERIFY(caught);
}

QTEST_MAIN(TestProgressTask)
#include "test_progresstask.moc"
