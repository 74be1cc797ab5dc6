#pragma once
// The library a session works with: the user's file, or the shipped content in memory when
// that file cannot be opened, and the ASL resolver and letter provider over it.

#include "code.h"
#include "fingerspelling.h"
#include "library.h"
#include "result.h"

#include <memory>
#include <optional>
#include <string>

namespace hc {

class SessionLibrary {
public:
    /// No library yet: the built-in resolver and letters.
    SessionLibrary();
    ~SessionLibrary();
    SessionLibrary(const SessionLibrary&) = delete;
    SessionLibrary& operator=(const SessionLibrary&) = delete;

    /// Opens the library at `path` (nullopt: the user's default library, created and seeded
    /// on first use). On failure the file is left untouched, the shipped content is opened in
    /// memory instead (isFallback()), and the error is returned.
    Status open(const std::optional<std::string>& path);

    /// The open library (the fallback one included), or nullptr.
    db::Library* library() const { return m_library.get(); }
    /// True when the user's library could not be opened and the built-in shapes stand in.
    bool isFallback() const { return m_fallback; }
    /// The open library file ("" for none or the fallback).
    std::string path() const;
    /// Why the last open() fell back to the built-in shapes (nullopt after a success).
    const std::optional<Error>& openError() const { return m_openError; }
    /// Resolves 0NAME0 through the library, then the built-in table. Replaced by open().
    const AslResolver& resolver() const { return m_resolver; }
    /// Fingerspelling shapes over resolver(). Replaced by open().
    const LetterProvider& letters() const { return m_letters; }

private:
    void use(std::unique_ptr<db::Library> library, bool fallback);

    // Declared in this order so the resolver (which points into the library) goes first.
    std::unique_ptr<db::Library> m_library;
    bool m_fallback = false;
    std::optional<Error> m_openError;
    AslResolver m_resolver;
    LetterProvider m_letters;
};

} // namespace hc
