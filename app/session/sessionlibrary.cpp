#include "sessionlibrary.h"

namespace hc {

SessionLibrary::SessionLibrary()
    : m_resolver(builtinAslResolver()), m_letters(builtinLetterProvider()) {}

SessionLibrary::~SessionLibrary() {
    // The resolver points into the library: it goes first.
    m_letters = nullptr;
    m_resolver = nullptr;
}

Status SessionLibrary::open(const std::optional<std::string>& path) {
    auto opened = db::openLibrary(path);
    if (opened) {
        use(std::move(opened).value(), false);
        m_openError.reset();
        return Ok{};
    }
    // The shipped content, in memory: the user's file is never touched.
    auto builtin = db::Library::open(":memory:");
    use(builtin ? std::move(builtin).value() : nullptr, true);
    m_openError = opened.error();
    return opened.error();
}

void SessionLibrary::use(std::unique_ptr<db::Library> library, bool fallback) {
    // The old resolver points into the old library: drop it before the library goes.
    m_resolver = builtinAslResolver();
    m_letters = builtinLetterProvider();
    m_library = std::move(library);
    m_fallback = fallback;
    if (m_library) {
        m_resolver = m_library->resolver();
        m_letters = letterProviderFrom(m_resolver);
    }
}

std::string SessionLibrary::path() const {
    return m_library && !m_fallback ? m_library->path() : std::string();
}

} // namespace hc
