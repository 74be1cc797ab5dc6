// Fuzz target for the lesson pack reader (app/session/lessonpack.h): any bytes as a zip file.
// Properties: a refused pack's message starts with the pack's name; an accepted pack has at
// least one lesson, file names a lesson or a module may have and no two alike, every file
// and the whole within the limits (the ratio too); written back with writeLessonPack, it
// reads back the same, and writing it again gives the same bytes.

#include "fuzz_check.h"
#include "lessonpack.h"

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>

namespace {

[[noreturn]] void fail(const char* what, std::string_view input) {
    hc::fuzz::fail("fuzz_lesson_pack", what, input);
}

bool sameFiles(const std::vector<hc::PackFile>& a, const std::vector<hc::PackFile>& b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].name != b[i].name || a[i].text != b[i].text)
            return false;
    return true;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    // Small limits, so that the fuzzer meets every one of them.
    hc::PackLimits limits;
    limits.maxEntries = 20;
    limits.maxFileBytes = 64u << 10;
    limits.maxLibraryBytes = 64u << 10;
    limits.maxTotalBytes = 256u << 10;
    limits.maxRatio = 50;
    limits.ratioAllowance = 16u << 10;
    auto pack = hc::readLessonPack(input, "fuzz.zip", limits);
    if (!pack) {
        if (pack.error().message.rfind("fuzz.zip: ", 0) != 0)
            fail("an error does not start with the pack's name", input);
        return 0;
    }
    if (pack->lessons.empty())
        fail("a pack without lessons was accepted", input);
    std::set<std::string> names;
    std::uint64_t total = pack->library.size();
    for (const auto* files : {&pack->lessons, &pack->modules})
        for (const hc::PackFile& f : *files) {
            if (!hc::validPackFileName(f.name, files == &pack->lessons))
                fail("a file name a pack may not hold was accepted", input);
            if (!names.insert(f.name).second)
                fail("two files of one name were accepted", input);
            if (f.text.size() > limits.maxFileBytes)
                fail("a file over the size limit was accepted", input);
            total += f.text.size();
        }
    if (pack->library.size() > limits.maxLibraryBytes || total > limits.maxTotalBytes ||
        total > limits.ratioAllowance + limits.maxRatio * size)
        fail("a pack over a size limit or the ratio was accepted", input);

    auto written = hc::writeLessonPack(*pack);
    if (!written)
        fail("an accepted pack cannot be written", input);
    hc::PackLimits generous = limits;
    generous.maxRatio = 1u << 30; // the written zip compresses differently
    auto back = hc::readLessonPack(*written, "fuzz.zip", generous);
    if (!back)
        fail("a written pack does not read back", input);
    if (!sameFiles(back->lessons, pack->lessons) || !sameFiles(back->modules, pack->modules) ||
        back->library != pack->library)
        fail("a written pack reads back different", input);
    auto again = hc::writeLessonPack(*back);
    if (!again || *again != *written)
        fail("writing a pack twice gives different bytes", input);
    return 0;
}
