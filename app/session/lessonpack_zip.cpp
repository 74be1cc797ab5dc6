// Reading and writing the zip file of a lesson pack with libarchive. The reader trusts
// nothing in the archive: every path, type and size is checked, and the bytes are counted as
// they are unpacked, so a header that lies about a size changes nothing.

#include "lessonpack.h"

#include <archive.h>
#include <archive_entry.h>

#include <memory>
#include <set>

namespace hc {
namespace {

using ReadArchive = std::unique_ptr<archive, decltype(&archive_read_free)>;
using WriteArchive = std::unique_ptr<archive, decltype(&archive_write_free)>;

constexpr std::string_view kLessonsFolder = "lessons/";
constexpr std::string_view kModulesFolder = "modules/";
constexpr std::size_t kMaxFileName = 100;

bool nameChar(char c, bool lesson) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           (lesson && (c == '-' || c == '.'));
}

std::string archiveError(archive* a) {
    const char* s = archive_error_string(a);
    return s ? s : "unknown error";
}

struct Unpacked {
    std::uint64_t total = 0;
    std::set<std::string>
        names; ///< file names, for duplicates (lessons and modules share a folder)
};

} // namespace

bool validPackFileName(std::string_view name, bool lesson) {
    if (name.size() < 5 || name.size() > kMaxFileName || name.substr(name.size() - 4) != ".lua" ||
        name.front() == '.' || name.find("..") != std::string_view::npos)
        return false;
    for (char c : name.substr(0, name.size() - 4))
        if (!nameChar(c, lesson))
            return false;
    return true;
}

Result<LessonPack> readLessonPack(std::string_view zip, const std::string& packName,
                                  const PackLimits& limits) {
    auto fail = [&packName](const std::string& why) {
        return Result<LessonPack>(Error{packName + ": " + why});
    };
    if (zip.size() > limits.maxPackBytes)
        return fail("the pack is larger than " + std::to_string(limits.maxPackBytes >> 20) +
                    " MiB");
    ReadArchive a(archive_read_new(), archive_read_free);
    if (!a)
        return fail("out of memory");
    archive_read_support_format_zip(a.get());
    if (archive_read_open_memory(a.get(), zip.data(), zip.size()) != ARCHIVE_OK)
        return fail("not a zip file (" + archiveError(a.get()) + ")");

    LessonPack pack;
    Unpacked seen;
    bool hasLibrary = false;
    const std::uint64_t ratioBudget = limits.ratioAllowance + limits.maxRatio * zip.size();
    std::string buffer;
    for (std::size_t index = 1;; ++index) {
        archive_entry* entry = nullptr;
        const int status = archive_read_next_header(a.get(), &entry);
        if (status == ARCHIVE_EOF)
            break;
        if (status != ARCHIVE_OK)
            return fail("entry " + std::to_string(index) + ": broken archive (" +
                        archiveError(a.get()) + ")");
        if (index > limits.maxEntries)
            return fail("more than " + std::to_string(limits.maxEntries) + " entries");
        const char* rawPath = archive_entry_pathname(entry);
        if (!rawPath)
            return fail("entry " + std::to_string(index) + ": its path cannot be read");
        const std::string path = rawPath;
        const std::string where = "entry " + std::to_string(index) + " (" + path + ")";
        if (path.empty() || path.front() == '/' || path.find('\\') != std::string::npos ||
            path.find("..") != std::string::npos || path.find(':') != std::string::npos)
            return fail(where + ": the path leaves the pack (no absolute paths, no '..')");
        if (archive_entry_hardlink(entry) || archive_entry_symlink(entry))
            return fail(where + ": a link, which a pack may not hold");
        const auto type = archive_entry_filetype(entry);
        if (type == AE_IFDIR) {
            const std::string folder = path.back() == '/' ? path : path + "/";
            if (folder != kLessonsFolder && folder != kModulesFolder)
                return fail(where + ": unexpected folder (a pack holds lessons/, modules/ and " +
                            std::string(kPackLibraryFile) + ")");
            continue;
        }
        if (type != AE_IFREG)
            return fail(where + ": not a regular file");
        if (archive_entry_is_encrypted(entry))
            return fail(where + ": encrypted");

        PackFile* file = nullptr;
        std::uint64_t fileLimit = limits.maxFileBytes;
        if (path == kPackLibraryFile) {
            if (hasLibrary)
                return fail(where + ": a second library file");
            hasLibrary = true;
            fileLimit = limits.maxLibraryBytes;
        } else {
            const bool lesson = path.rfind(kLessonsFolder, 0) == 0;
            const bool module = path.rfind(kModulesFolder, 0) == 0;
            const std::string name = path.substr(lesson   ? kLessonsFolder.size()
                                                 : module ? kModulesFolder.size()
                                                          : 0);
            if ((!lesson && !module) || !validPackFileName(name, lesson))
                return fail(where + ": not a lesson (lessons/NAME.lua), a module " +
                            "(modules/NAME.lua, NAME letters, digits and '_') or " +
                            std::string(kPackLibraryFile));
            if (!seen.names.insert(name).second)
                return fail(where + ": a second file named " + name);
            auto& list = lesson ? pack.lessons : pack.modules;
            list.push_back({name, {}});
            file = &list.back();
        }
        // Unpack, counting: the sizes the archive declares are not trusted.
        std::string& out = file ? file->text : pack.library;
        out.clear();
        buffer.resize(64u << 10);
        for (;;) {
            const la_ssize_t n = archive_read_data(a.get(), buffer.data(), buffer.size());
            if (n < 0)
                return fail(where + ": cannot unpack (" + archiveError(a.get()) + ")");
            if (n == 0)
                break;
            seen.total += static_cast<std::uint64_t>(n);
            if (out.size() + static_cast<std::size_t>(n) > fileLimit)
                return fail(where + ": larger than " + std::to_string(fileLimit >> 10) + " KiB");
            if (seen.total > limits.maxTotalBytes)
                return fail("unpacks to more than " + std::to_string(limits.maxTotalBytes >> 20) +
                            " MiB");
            if (seen.total > ratioBudget)
                return fail(where + ": unpacks to more than " + std::to_string(limits.maxRatio) +
                            " times the pack's size (a zip bomb?)");
            out.append(buffer.data(), static_cast<std::size_t>(n));
        }
    }
    if (pack.lessons.empty())
        return fail("no lessons in the pack (lessons/NAME.lua)");
    return pack;
}

Result<std::string> writeLessonPack(const LessonPack& pack) {
    WriteArchive a(archive_write_new(), archive_write_free);
    if (!a)
        return Error{"out of memory"};
    std::string zip;
    archive_write_set_format_zip(a.get());
    archive_write_set_bytes_in_last_block(a.get(), 1);
    const auto write = [](archive*, void* data, const void* buffer, std::size_t n) -> la_ssize_t {
        static_cast<std::string*>(data)->append(static_cast<const char*>(buffer), n);
        return static_cast<la_ssize_t>(n);
    };
    if (archive_write_open(a.get(), &zip, nullptr, write, nullptr) != ARCHIVE_OK)
        return Error{"cannot write the pack (" + archiveError(a.get()) + ")"};
    std::unique_ptr<archive_entry, decltype(&archive_entry_free)> entry(archive_entry_new(),
                                                                        archive_entry_free);
    auto add = [&](const std::string& path, const std::string& text) -> Status {
        archive_entry_clear(entry.get());
        archive_entry_set_pathname(entry.get(), path.c_str());
        archive_entry_set_filetype(entry.get(), AE_IFREG);
        archive_entry_set_perm(entry.get(), 0644);
        archive_entry_set_size(entry.get(), static_cast<la_int64_t>(text.size()));
        archive_entry_set_mtime(entry.get(), 1577836800, 0); // fixed: the same pack, the same bytes
        if (archive_write_header(a.get(), entry.get()) != ARCHIVE_OK ||
            (!text.empty() && archive_write_data(a.get(), text.data(), text.size()) !=
                                  static_cast<la_ssize_t>(text.size())))
            return Error{"cannot write " + path + " into the pack (" + archiveError(a.get()) + ")"};
        return Ok{};
    };
    for (const PackFile& f : pack.lessons)
        if (Status s = add(std::string(kLessonsFolder) + f.name, f.text); !s)
            return s.error();
    for (const PackFile& f : pack.modules)
        if (Status s = add(std::string(kModulesFolder) + f.name, f.text); !s)
            return s.error();
    if (!pack.library.empty())
        if (Status s = add(std::string(kPackLibraryFile), pack.library); !s)
            return s.error();
    if (archive_write_close(a.get()) != ARCHIVE_OK)
        return Error{"cannot finish the pack (" + archiveError(a.get()) + ")"};
    return zip;
}

} // namespace hc
