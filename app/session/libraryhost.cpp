#include "libraryhost.h"

#include "entry.h"
#include "library.h"
#include "spelling_path.h"

namespace hc {

LibraryHost::LibraryHost(db::Library* library) {
    adopt(library);
}

LibraryHost::~LibraryHost() = default;

void LibraryHost::adopt(db::Library* library) {
    m_library = library;
    // The library's own ASL shapes (then the built-in ones) spell words and resolve 0X0.
    m_resolver = library ? library->resolver() : AslResolver{};
    m_letters = library ? letterProviderFrom(m_resolver) : LetterProvider{};
}

void LibraryHost::openOnFirstUse(std::optional<std::string> path,
                                 std::function<void(const Error&)> onFailure) {
    adopt(nullptr);
    m_owned.reset();
    m_deferred = true;
    m_path = std::move(path);
    m_onFailure = std::move(onFailure);
    m_opened.reset();
}

Status LibraryHost::open() {
    if (!m_deferred)
        return Ok{};
    if (m_opened)
        return *m_opened;
    auto opened = db::openLibrary(m_path);
    if (!opened) {
        m_opened = Status(opened.error());
        return *m_opened;
    }
    m_owned = std::move(opened).value();
    adopt(m_owned.get());
    m_opened = Status(Ok{});
    return *m_opened;
}

db::Library* LibraryHost::library() {
    if (m_deferred && !m_opened)
        if (Status s = open(); !s && m_onFailure)
            m_onFailure(s.error());
    return m_library;
}

std::optional<std::string> LibraryHost::codeOf(std::string_view name) {
    db::Library* lib = library();
    return lib ? lib->codeOf(name) : std::nullopt;
}

std::optional<std::vector<std::string>> LibraryHost::namesIn(std::string_view category) {
    const std::optional<db::Category> c = db::categoryFromName(category);
    db::Library* lib = c ? library() : nullptr;
    if (!lib)
        return std::nullopt;
    auto entries = lib->list(*c);
    if (!entries)
        return std::nullopt;
    std::vector<std::string> names;
    for (const db::Entry& e : *entries)
        names.push_back(e.name);
    return names;
}

const AslResolver* LibraryHost::resolver() {
    return library() ? &m_resolver : nullptr;
}

const LetterProvider& LibraryHost::letters() {
    return library() ? m_letters : builtinLetterProvider();
}

const TransitionPlanner* LibraryHost::transitionPlanner() {
    return &builtinTransitionPlanner();
}

} // namespace hc
