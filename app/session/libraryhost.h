#pragma once
// The lesson host (scripting/lesson_host.h) over a db::Library, for every front end: the
// desktop's lessons read the session's open library, handcode-cli's the --db file or the
// user's library, opened only when a lesson first asks for an entry. Qt-free.

#include "lesson_host.h"
#include "result.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hc {

namespace db {
class Library;
} // namespace db

class LibraryHost : public scripting::LessonHost {
public:
    /// Over `library`, not owned (null: no entries, the built-in letter shapes).
    explicit LibraryHost(db::Library* library = nullptr);
    ~LibraryHost() override;
    LibraryHost(const LibraryHost&) = delete;
    LibraryHost& operator=(const LibraryHost&) = delete;

    /// Makes the host open (and own) the library at `path` (nullopt: the user's library) when
    /// a lesson first asks for an entry, a category or a letter shape, or at open().
    /// `onFailure` hears once why it could not; the host then has no entries.
    void openOnFirstUse(std::optional<std::string> path,
                        std::function<void(const Error&)> onFailure = {});
    /// Opens that library now; every later call gives the same status. Ok without one.
    Status open();
    /// The library the host reads (after opening it), or null.
    db::Library* library();

    std::optional<std::string> codeOf(std::string_view name) override;
    std::optional<std::vector<std::string>> namesIn(std::string_view category) override;
    const AslResolver* resolver() override;
    const LetterProvider& letters() override;
    /// core/hand's collision-aware planner (builtinTransitionPlanner()).
    const TransitionPlanner* transitionPlanner() override;

private:
    void adopt(db::Library* library);

    db::Library* m_library = nullptr;
    std::unique_ptr<db::Library> m_owned;
    bool m_deferred = false;
    std::optional<std::string> m_path;
    std::function<void(const Error&)> m_onFailure;
    std::optional<Status> m_opened;
    AslResolver m_resolver;
    LetterProvider m_letters;
};

} // namespace hc
