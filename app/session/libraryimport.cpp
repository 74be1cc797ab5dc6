#include "libraryimport.h"

#include "text.h"

#include <map>
#include <set>

namespace hc {

ImportPlan ImportPlan::prepare(db::Library& library, std::string text, std::string sourceName,
                               const ImportProgress& progress) {
    ImportPlan plan;
    plan.m_library = &library;
    plan.m_text = std::move(text);
    plan.m_source = std::move(sourceName);
    plan.m_parsed = db::parseLibraryText(plan.m_text, plan.m_source);
    if (!plan.m_parsed.errors.empty())
        return plan;
    const std::size_t total = plan.m_parsed.entries.size();
    for (std::size_t i = 0; i < total; ++i) {
        // Progress in chunks: a callback per entry would cost more than the look-up.
        if (progress && i % 256 == 0 && !progress(i, total)) {
            plan.m_cancelled = true;
            return plan;
        }
        const db::Entry& e = plan.m_parsed.entries[i].entry;
        auto found = library.find(e.name);
        if (!found) {
            plan.m_parsed.errors.push_back(
                text::relocate(found.error(), plan.m_parsed.entries[i].line));
            return plan;
        }
        if (*found)
            plan.m_duplicates.push_back({i, e.name, **found});
    }
    if (progress)
        progress(total, total);
    return plan;
}

bool ImportPlan::nameTaken(const std::string& name) const {
    for (const db::ParsedEntry& p : m_parsed.entries)
        if (text::equalsIgnoreCase(p.entry.name, name))
            return true;
    if (!m_library)
        return false;
    auto found = m_library->find(name);
    return !found || found->has_value();
}

std::string ImportPlan::suggestName(const std::string& name) const {
    for (int n = 2; n < 10000; ++n) {
        std::string candidate = name + " (" + std::to_string(n) + ")";
        if (!nameTaken(candidate))
            return candidate;
    }
    return name + " (copy)";
}

db::ImportReport ImportPlan::run(db::Library& library,
                                 const std::vector<DuplicateDecision>& decisions,
                                 int* skipped) const {
    db::ImportReport report;
    if (skipped)
        *skipped = 0;
    if (!m_parsed.errors.empty()) {
        report.problems = m_parsed.errors;
        return report;
    }
    if (m_duplicates.empty()) // the text as it is: positions are the file's own
        return library.importText(m_text, m_source);
    if (decisions.size() != m_duplicates.size()) {
        report.problems.push_back(Error{"a decision is needed for every duplicate name"});
        return report;
    }

    // The entries as decided, written again as library text; each line of that text is
    // mapped back to the entry's line (and code column) in the original.
    std::map<std::size_t, const DuplicateDecision*> decided;
    for (std::size_t d = 0; d < m_duplicates.size(); ++d)
        decided[m_duplicates[d].entry] = &decisions[d];
    std::vector<db::Entry> entries;
    std::vector<std::size_t> origin; // index in m_parsed.entries of each written entry
    std::set<std::string> newNames;
    for (std::size_t i = 0; i < m_parsed.entries.size(); ++i) {
        db::Entry e = m_parsed.entries[i].entry;
        if (auto it = decided.find(i); it != decided.end()) {
            const DuplicateDecision& d = *it->second;
            if (d.choice == DuplicateChoice::Skip) {
                if (skipped)
                    ++*skipped;
                continue;
            }
            if (d.choice == DuplicateChoice::Rename) {
                const int line = m_parsed.entries[i].line;
                if (Status s = db::validateName(d.newName); !s) {
                    report.problems.push_back(text::relocate(
                        Error{"new name for '" + e.name + "': " + s.error().message}, line));
                    continue;
                }
                if (nameTaken(d.newName) || !newNames.insert(db::foldCase(d.newName)).second) {
                    report.problems.push_back(text::relocate(
                        Error{"new name '" + d.newName + "' is taken too"}, line));
                    continue;
                }
                e.name = d.newName;
            }
        }
        entries.push_back(std::move(e));
        origin.push_back(i);
    }
    if (!report.problems.empty())
        return report;
    if (entries.empty())
        return report; // everything skipped: nothing to do

    const std::string rewritten = db::formatLibraryText(entries);
    db::ImportOptions options;
    options.replace = true; // only the entries the user chose to replace still collide
    report = library.importText(rewritten, m_source, options);
    if (report.ok())
        return report;

    // The rewritten text read again gives each written entry's line and code column (the
    // keys, after any timing words), in the order written.
    const db::ParsedText written = db::parseLibraryText(rewritten, m_source);
    for (Error& e : report.problems) {
        for (std::size_t k = 0; k < written.entries.size() && k < entries.size(); ++k) {
            if (written.entries[k].line != e.line)
                continue;
            const db::ParsedEntry& from = m_parsed.entries[origin[k]];
            const int codeColumn = written.entries[k].codeColumn;
            e.line = from.line;
            if (e.column >= codeColumn)
                e.column = e.column - codeColumn + from.codeColumn;
            break;
        }
    }
    return report;
}

} // namespace hc
