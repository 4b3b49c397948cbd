// libFuzzer target for the edit-script reader (EditScript::fromJson, what
// EditScript::readFile and kinema-cli apply --script do with a file's bytes)
// and the parameter reading of the operations it holds, also linked into
// the ctest replay of tests/fuzz/script/seeds and tests/fuzz/script/regressions
// (replay.cpp).
//
// Contract under test: any input either reads or is refused with a reason;
// what toJson writes reads back to the same text. Replayed on the first
// second of the CMU walk (the built-in techniques and pose propagation, as
// kinema-cli apply has them), every operation either applies or is refused
// with a message; nothing escapes, nothing crashes. The clip stays finite
// with unit rotations, and undoing everything gives its bits back.
#include <editing/editscript.h>
#include <editing/techniqueregistry.h>
#include <formats/bvhreader.h>
#include <posepropagation.h>

#include <document/document.h>

#include <testpaths.h>

#include <QCoreApplication>
#include <QJsonDocument>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

using namespace kinema;

[[noreturn]] void bug(const char* what, const QString& detail = {})
{
    std::fprintf(stderr, "fuzz_editscriptreader: %s %s\n", what, detail.toLocal8Bit().constData());
    std::abort();
}

struct Fixture {
    int argc = 1;
    char name[16] = "fuzz";
    char* argv[2] = {name, nullptr};
    QCoreApplication application{argc, argv};
    PosePropagationTechnique propagation;
    TechniqueRegistry registry;
    Clip clip;

    Fixture()
    {
        if (!registry.registerTechnique(&propagation, PluginMetadata{}))
            bug("cannot register pose propagation");
        const Motion walk = BvhReader::readFile(test::dataDir() + "/mocap/walk_cmu_05_01.bvh").slice(0, 120);
        clip = prepareClip(walk, QStringLiteral("walk"), QStringLiteral("walk_cmu_05_01.bvh"));
    }
    ~Fixture() { registry.unregisterTechnique(&propagation); }
};

Fixture& fixture()
{
    static Fixture f;
    return f;
}

bool sameBits(const Motion& a, const Motion& b)
{
    const auto bytes = [](const auto& v) { return v.size() * sizeof(v.front()); };
    return a.rotations().size() == b.rotations().size() && a.translations().size() == b.translations().size() &&
           std::memcmp(a.rotations().data(), b.rotations().data(), bytes(a.rotations())) == 0 &&
           (a.translations().empty() ||
            std::memcmp(a.translations().data(), b.translations().data(), bytes(a.translations())) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    Fixture& f = fixture();
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    EditScriptError error;
    const std::optional<EditScript> script = EditScript::fromJson(bytes, QStringLiteral("fuzz.json"), &error);
    if (!script) {
        if (std::getenv("KINEMA_FUZZ_VERBOSE"))
            std::fprintf(stderr, "%s\n", error.message().toLocal8Bit().constData());
        if (error.reason.isEmpty())
            bug("a refusal without a reason");
        return 0;
    }
    // What is written reads back to the same text. (Qt's JSON writer once
    // lost a U+FEFF at the start of a string, reordering the keys; the
    // reader now refuses one: regressions/bom_inside_a_key*.json.)
    const QByteArray written = script->toJson();
    const std::optional<EditScript> saved = EditScript::fromJson(written, QStringLiteral("saved"), &error);
    if (!saved)
        bug("the written script does not read back", error.message());
    if (saved->toJson() != written)
        bug("the written script does not read back as it was",
            QString::fromUtf8(written + "\nread back as\n" + saved->toJson()));

    Document document;
    document.reset({f.clip}, {}, QStringLiteral("fuzz.kinema"));
    const ClipId clip = document.firstClip();
    const RunResult result = f.registry.runScript(document, clip, script->operations());
    if (std::getenv("KINEMA_FUZZ_VERBOSE"))
        std::fprintf(stderr, "%s\n", result.ok ? "applied" : result.message.toLocal8Bit().constData());
    if (!result.ok && result.message.isEmpty())
        bug("an operation refused without a message");
    const Motion& edited = document.clip(clip)->motion;
    for (const Eigen::Quaterniond& q : edited.rotations())
        if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-6)
            bug("an edit left a rotation that is not a finite unit quaternion");
    document.undoStack().setIndex(0);
    if (!sameBits(document.clip(clip)->motion, f.clip.motion))
        bug("undoing every edit does not give the clip back");
    return 0;
}
