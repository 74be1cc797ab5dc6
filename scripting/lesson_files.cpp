#include "lesson_files.h"

#include "paths.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

namespace hc::scripting {
namespace {

constexpr std::uintmax_t kMaxLessonBytes = 1u << 20;

bool isDir(const std::string& path) {
    std::error_code ec;
    return !path.empty() && std::filesystem::is_directory(path, ec);
}

// An installed program finds its lessons beside itself (PREFIX/bin -> PREFIX/share/...), so a
// package never reads the source tree it was built from, and an installed tree can be moved.
std::string installedBesideExecutable() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec || exe.parent_path().filename() != "bin")
        return "";
    return (exe.parent_path().parent_path() / HANDCODE_LESSONS_INSTALL_SUBDIR).string();
}

} // namespace

std::string shippedLessonsDir() {
    for (const std::string& dir :
         {installedBesideExecutable(), std::string(HANDCODE_LESSONS_SOURCE_DIR),
          std::string(HANDCODE_LESSONS_INSTALL_DIR)})
        if (isDir(dir))
            return dir;
    return "";
}

std::string shippedModulesDir() {
    const std::string shipped = shippedLessonsDir();
    return shipped.empty() ? "" : (std::filesystem::path(shipped) / "shared").string();
}

std::vector<std::string> moduleFolders(const std::string& lessonPath) {
    std::string own = std::filesystem::path(lessonPath).parent_path().string();
    std::vector<std::string> dirs{own.empty() ? std::string(".") : own};
    const std::string shared = shippedModulesDir();
    std::error_code ec;
    if (!shared.empty() && !std::filesystem::equivalent(dirs.front(), shared, ec))
        dirs.push_back(shared);
    return dirs;
}

Result<std::string> userLessonsDir() {
    auto folder = userDataFolder();
    if (!folder)
        return folder.error();
    return (std::filesystem::path(*folder) / "lessons").string();
}

Result<std::string> readLessonSource(const std::string& path) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec)
        return Error{path + ": cannot read the file (" + ec.message() + ")"};
    if (size > kMaxLessonBytes)
        return Error{path + ": the file is larger than a lesson may be (1 MiB)"};
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return Error{path + ": cannot open the file"};
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad())
        return Error{path + ": cannot read the file"};
    return text;
}

Result<std::vector<LessonFile>> listLessons(const std::string& dir, const SandboxLimits& limits) {
    if (!isDir(dir))
        return Error{dir + ": not a folder"};
    std::vector<LessonFile> files;
    std::error_code ec;
    for (const auto& item : std::filesystem::directory_iterator(dir, ec)) {
        if (item.path().extension() != ".lua" || !item.is_regular_file(ec))
            continue;
        LessonFile file;
        file.path = item.path().string();
        auto source = readLessonSource(file.path);
        if (!source) {
            file.info = source.error();
        } else {
            auto header = readLessonHeader(*source, file.path, limits);
            if (header && !*header)
                continue; // a module, not a lesson
            file.info = header ? Result<LessonInfo>(**header) : Result<LessonInfo>(header.error());
        }
        files.push_back(std::move(file));
    }
    if (ec)
        return Error{dir + ": cannot list the folder (" + ec.message() + ")"};
    std::sort(files.begin(), files.end(), [](const LessonFile& a, const LessonFile& b) {
        const int la = a.info ? a.info->level : 1000;
        const int lb = b.info ? b.info->level : 1000;
        return la != lb ? la < lb : a.path < b.path;
    });
    return files;
}

} // namespace hc::scripting
