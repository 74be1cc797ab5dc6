#pragma once
// Splitting the skinning's independent loops between the calling thread and one helper thread
// (docs/skinning.md, "The same floats on every path"). The work is cut into chunks that both
// threads claim as they go, so the result never depends on who ran what, and a helper slow to
// wake (or busy with another caller) costs nothing: the caller then runs every chunk itself.

#include <cstddef>
#include <functional>

namespace hc::mesh {

/// Calls body(k) once for every k in [0, chunks), on this thread and the process's helper
/// thread (started on first use), and returns when every call has returned. The calls must
/// write disjoint data. With one chunk, or when HANDCODE_SKIN_THREADS=1 is set, or when
/// another thread is already using the helper, every call runs on this thread. With
/// `callerFirst`, chunk 0 runs on this thread, first (a long serial one: were the helper to take
/// it and then be preempted by another process, the caller would wait for it).
void runChunks(std::size_t chunks, const std::function<void(std::size_t)>& body,
               bool callerFirst = false);

/// Whether runChunks() uses the helper thread at all (false with HANDCODE_SKIN_THREADS=1 or on
/// a machine with one core).
bool chunksRunInParallel();

} // namespace hc::mesh
