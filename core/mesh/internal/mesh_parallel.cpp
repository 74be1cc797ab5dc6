#include "mesh_parallel.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <system_error>
#include <thread>

namespace hc::mesh {
namespace {

// After a job the helper watches for the next one this long before it sleeps: the skinning's
// loops come a fraction of a millisecond apart, and waking a sleeping thread can take longer
// than a loop.
constexpr auto kSpin = std::chrono::microseconds(400);

void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#else
    std::this_thread::yield();
#endif
}

struct Job {
    std::size_t chunks = 0;
    const std::function<void(std::size_t)>* body = nullptr;
    std::atomic<std::size_t> next{0}, done{0};
    bool callerFirst = false; // chunk 0 is the caller's (next starts at 1)

    // The caller's part: its own chunk 0, if any, then claims as the helper does.
    void call() {
        if (callerFirst) {
            (*body)(0);
            done.fetch_add(1, std::memory_order_release);
        }
        work();
    }

    // Claims and runs chunks until none is left.
    void work() {
        for (;;) {
            const std::size_t k = next.fetch_add(1, std::memory_order_relaxed);
            if (k >= chunks)
                return;
            (*body)(k);
            done.fetch_add(1, std::memory_order_release);
        }
    }
};

class Helper {
public:
    // The process's helper, or null when the loops run on the caller alone. Never destroyed:
    // a skin computed while other statics are torn down still finds it.
    static Helper* instance() {
        static Helper* const helper = [] {
            const char* env = std::getenv("HANDCODE_SKIN_THREADS");
            if ((env && std::strcmp(env, "1") == 0) || std::thread::hardware_concurrency() < 2)
                return static_cast<Helper*>(nullptr);
            auto* h = new Helper;
            try {
                h->m_thread = std::thread([h] { h->loop(); });
                h->m_thread.detach();
            } catch (const std::system_error&) {
                delete h;
                return static_cast<Helper*>(nullptr);
            }
            return h;
        }();
        return helper;
    }

    // Runs `job` here and on the helper; false (nothing run) if another caller has it.
    bool run(Job& job) {
        std::unique_lock<std::mutex> caller(m_caller, std::try_to_lock);
        if (!caller.owns_lock())
            return false;
        std::uint64_t generation;
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_job = &job;
            generation = m_posted.load(std::memory_order_relaxed) + 1;
            m_posted.store(generation, std::memory_order_release);
        }
        m_wake.notify_one();
        job.call();
        while (job.done.load(std::memory_order_acquire) < job.chunks)
            relax();
        // The helper may still be between chunks (finding none left): wait until it is out.
        std::unique_lock<std::mutex> lock(m_mutex);
        m_job = nullptr;
        if (m_taken == generation)
            m_left.wait(lock, [&] { return m_leftGeneration == generation; });
        return true;
    }

private:
    void loop() {
        std::uint64_t seen = 0;
        for (;;) {
            // (The clock is read every few dozen pauses: reading it is dearer than a pause.)
            const auto until = std::chrono::steady_clock::now() + kSpin;
            for (int spin = 0; m_posted.load(std::memory_order_acquire) == seen; ++spin) {
                relax();
                if (spin % 32 == 31 && std::chrono::steady_clock::now() >= until)
                    break;
            }
            Job* job = nullptr;
            {
                std::unique_lock<std::mutex> lock(m_mutex);
                m_wake.wait(lock, [&] { return m_posted.load() != seen; });
                seen = m_posted.load();
                job = m_job;
                if (!job)
                    continue; // the caller finished it alone and took it back
                m_taken = seen;
            }
            job->work();
            {
                std::lock_guard<std::mutex> lock(m_mutex);
                m_leftGeneration = seen;
            }
            m_left.notify_all();
        }
    }

    std::mutex m_caller; // one caller at a time
    std::mutex m_mutex;  // guards the fields below (m_posted is also read without it)
    std::condition_variable m_wake, m_left;
    Job* m_job = nullptr;
    std::atomic<std::uint64_t> m_posted{0};
    std::uint64_t m_taken = 0, m_leftGeneration = 0;
    std::thread m_thread;
};

} // namespace

bool chunksRunInParallel() {
    return Helper::instance() != nullptr;
}

void runChunks(std::size_t chunks, const std::function<void(std::size_t)>& body, bool callerFirst) {
    Job job;
    job.chunks = chunks;
    job.body = &body;
    job.callerFirst = callerFirst && chunks > 0;
    job.next.store(job.callerFirst ? 1 : 0, std::memory_order_relaxed);
    Helper* helper = chunks > 1 ? Helper::instance() : nullptr;
    if (helper && helper->run(job))
        return;
    job.call();
}

} // namespace hc::mesh
