#include <analysis/random.h>

#include <QTest>

#include <set>

using namespace kinema;

class TestRandom : public QObject {
    Q_OBJECT

private slots:
    void seedingIsTheReferenceSplitMix();
    void sameSeedSameStream();
    void drawsStayInRange();
};

void TestRandom::seedingIsTheReferenceSplitMix()
{
    // splitmix64 from state 0 (Vigna's reference): the first outputs are
    // fixed numbers, so every machine and standard library seeds alike.
    uint64_t state = 0;
    QCOMPARE(splitMix64(state), 0xe220a8397b1dcdafull);
    QCOMPARE(splitMix64(state), 0x6e789e6aa1b965f4ull);
}

void TestRandom::sameSeedSameStream()
{
    // xoshiro256** over that seeding: one seed, one stream; seeds next to
    // each other give unrelated streams.
    Random a(1), b(1), c(2);
    for (int i = 0; i < 100; ++i) {
        const uint64_t x = a.next();
        QCOMPARE(b.next(), x);
        QVERIFY(c.next() != x);
    }
}

void TestRandom::drawsStayInRange()
{
    Random random(7);
    std::set<uint64_t> faces;
    for (int i = 0; i < 1000; ++i) {
        const double u = random.uniform();
        QVERIFY(u >= 0.0 && u < 1.0);
        const uint64_t face = random.below(7);
        QVERIFY(face < 7);
        faces.insert(face);
    }
    QCOMPARE(faces.size(), size_t(7));  // every face turns up in a thousand throws
}

QTEST_APPLESS_MAIN(TestRandom)
#include "test_random.moc"
