#pragma once
// A library import the user steers: the text is read and checked first, entries whose names
// the library already has are listed, the user decides for each (skip, replace, rename), and
// then the import runs all-or-nothing (db::Library::importText), its problems reported with
// the lines and columns of the original text. No widgets: app/desktop asks the questions.

#include "library.h"
#include "library_format.h"
#include "result.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace hc {

enum class DuplicateChoice { Skip, Replace, Rename };

/// An entry of the text whose name the library already holds.
struct Duplicate {
    std::size_t entry = 0; ///< index among the text's entries
    std::string name;      ///< as the text writes it
    db::Entry existing;    ///< the library's entry of that name
};

struct DuplicateDecision {
    DuplicateChoice choice = DuplicateChoice::Skip;
    std::string newName; ///< for Rename
};

/// Called with (entries checked, entries in all); return false to cancel.
using ImportProgress = std::function<bool(std::size_t done, std::size_t total)>;

class ImportPlan {
public:
    /// Reads `text` and looks up every name in `library`, reporting progress as it goes.
    static ImportPlan prepare(db::Library& library, std::string text, std::string sourceName,
                              const ImportProgress& progress = {});

    /// Problems of the text's structure (line-numbered): the import is refused when any.
    const std::vector<Error>& problems() const { return m_parsed.errors; }
    const std::vector<Duplicate>& duplicates() const { return m_duplicates; }
    std::size_t entryCount() const { return m_parsed.entries.size(); }
    bool cancelled() const { return m_cancelled; }
    /// A free name for renaming `name`: "name (2)", "name (3)", ...
    std::string suggestName(const std::string& name) const;

    /// Imports with one decision per duplicate (in duplicates() order). All-or-nothing: when
    /// the report has problems, the library is unchanged. `skipped` counts skipped entries.
    db::ImportReport run(db::Library& library, const std::vector<DuplicateDecision>& decisions,
                         int* skipped = nullptr) const;

private:
    bool nameTaken(const std::string& name) const;

    db::Library* m_library = nullptr;
    std::string m_text;
    std::string m_source;
    db::ParsedText m_parsed;
    std::vector<Duplicate> m_duplicates;
    bool m_cancelled = false;
};

} // namespace hc
