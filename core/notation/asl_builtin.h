#pragma once
// The built-in table of named handshapes used for ASL references (`0B0`) until the
// library database provides the lookup: the paper's Tables 1 and 2 and the manual alphabet.

#include "dof.h"

#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace hc {

/// Name -> compact code text of every built-in shape; names are letters only, unique
/// ignoring case, so each can be written between zeros.
const std::vector<std::pair<std::string_view, std::string_view>>& builtinAslTable();

/// The pose of a built-in shape by name (case-insensitive), or nullopt.
std::optional<PoseVector> builtinAslPose(std::string_view name);

} // namespace hc
