// The corrective generator's own defaultSkinCorrectives(): none, since it fits them.

#include "correctives.h"

namespace hc {

const SkinCorrectives* defaultSkinCorrectives(const HandMesh&) {
    return nullptr;
}

} // namespace hc
