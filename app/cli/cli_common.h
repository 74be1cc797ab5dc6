#pragma once
// Helpers shared by the handcode-cli commands.

#include "commands.h"

#include "code.h"
#include "result.h"
#include "rigged_hand.h"

#include <memory>

namespace hc::cli {

/// The ASL resolver for a command: the library of --db (or the user's default library)
/// opened lazily on the first ASL reference (at once, and checked, when --db is given).
Result<AslResolver> openResolver(const Args& args);

/// The rigged hand of --hand FILE (a .gltf, .glb or mapping file, docs/rigs.md), on the side
/// --left asks for or else its own; null without the option.
Result<std::shared_ptr<rig::RiggedHand>> openHand(const Args& args);

} // namespace hc::cli
