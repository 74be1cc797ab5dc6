#include "library_resolver.h"

#include "entry.h"

#include <map>
#include <memory>
#include <set>

namespace hc::db {
namespace {

// Deep enough for any sensible chain of references, shallow enough for the stack.
constexpr std::size_t kMaxDepth = 32;

struct ResolverState {
    CodeLookup lookup;
    std::map<std::string, std::optional<PoseVector>> cache; ///< by folded name
    std::set<std::string> inProgress;                       ///< the current chain
    AslResolver self;                                       ///< weak: set by makeResolver

    std::optional<PoseVector> resolve(std::string_view name) {
        std::string key = foldCase(name);
        if (auto it = cache.find(key); it != cache.end())
            return it->second;
        if (inProgress.count(key) || inProgress.size() >= kMaxDepth)
            return std::nullopt; // a cycle: not cached, the outer level reports it
        std::optional<std::string> code = lookup(name);
        std::optional<PoseVector> pose;
        if (!code)
            pose = builtinAslResolver()(name);
        else if (!Entry::isAnimationText(*code)) {
            inProgress.insert(key);
            ParseOptions options;
            options.ignoreWhitespace = false;
            options.resolver = &self;
            if (auto r = parseCode(*code, options))
                pose = *r;
            inProgress.erase(key);
        }
        cache.emplace(key, pose);
        return pose;
    }
};

} // namespace

AslResolver makeResolver(CodeLookup lookup) {
    auto state = std::make_shared<ResolverState>();
    state->lookup = std::move(lookup);
    // The state's own resolver holds a raw pointer: a shared_ptr would be a reference cycle.
    ResolverState* raw = state.get();
    state->self = [raw](std::string_view name) { return raw->resolve(name); };
    return [state](std::string_view name) { return state->resolve(name); };
}

} // namespace hc::db
