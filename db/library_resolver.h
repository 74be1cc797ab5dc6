#pragma once
// ASL references (`0B0`) resolved through named codes, e.g. the entries of the library.

#include "code.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace hc::db {

/// The code text stored under a name (case-insensitive), or nullopt.
using CodeLookup = std::function<std::optional<std::string>(std::string_view name)>;

/// A resolver that parses the looked-up code (which may itself use references), caches the
/// poses, reports a reference cycle as unknown, and falls back to the built-in table for
/// names the lookup does not know. Animations cannot be referenced.
AslResolver makeResolver(CodeLookup lookup);

} // namespace hc::db
