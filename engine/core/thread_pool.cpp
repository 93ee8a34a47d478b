// Pinned worker pool; see thread_pool.h.
#include "core/thread_pool.h"

#include "core/thread_name.h"

#include <pthread.h>
#include <sched.h>
#include <string>
#include <utility>

namespace ls {

namespace {

// The cores this process may use, read once before any thread of ours is pinned (pinned threads
// pass their one-core mask on to the threads they create).
const cpu_set_t& processCores() {
    static const cpu_set_t cores = [] {
        cpu_set_t set;
        CPU_ZERO(&set);
        if (sched_getaffinity(0, sizeof(set), &set) != 0) {
            CPU_SET(0, &set);
        }
        return set;
    }();
    return cores;
}

} // namespace

void pinCurrentThread(unsigned coreIndex) {
    const cpu_set_t& allowed = processCores();
    const int cores = CPU_COUNT(&allowed);
    if (cores <= 0) {
        return;
    }
    int wanted = static_cast<int>(coreIndex % static_cast<unsigned>(cores));
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
        if (CPU_ISSET(cpu, &allowed) && wanted-- == 0) {
            cpu_set_t one;
            CPU_ZERO(&one);
            CPU_SET(cpu, &one);
            pthread_setaffinity_np(pthread_self(), sizeof(one), &one);
            return;
        }
    }
}

ThreadPool::ThreadPool(unsigned threads) {
    if (threads == 0) {
        threads = std::max(1u, std::thread::hardware_concurrency());
    }
    processCores();
    for (unsigned i = 1; i < threads; ++i) {
        workers_.emplace_back([this, i] { workerLoop(i); });
    }
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (auto& worker : workers_) {
        worker.join();
    }
}

void ThreadPool::runItems(unsigned threadIndex) {
    std::unique_lock lock(mutex_);
    while (next_ < count_) {
        const size_t item = next_++;
        lock.unlock();
        std::exception_ptr thrown;
        try {
            (*body_)(item, threadIndex);
        } catch (...) {
            thrown = std::current_exception();
        }
        lock.lock();
        if (thrown) {
            if (!failure_) {
                failure_ = thrown;
            }
            next_ = count_; // hand out no more items
        }
    }
}

void ThreadPool::workerLoop(unsigned index) {
    pinCurrentThread(index);
    nameThisThread("ls-pool-" + std::to_string(index));
    unsigned long seen = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) {
            return;
        }
        seen = generation_;
        ++busy_;
        lock.unlock();
        runItems(index);
        lock.lock();
        if (--busy_ == 0) {
            done_.notify_all();
        }
    }
}

void ThreadPool::parallelFor(size_t count, const std::function<void(size_t, unsigned)>& body) {
    {
        std::lock_guard lock(mutex_);
        body_ = &body;
        count_ = count;
        next_ = 0;
        ++generation_;
    }
    wake_.notify_all();
    runItems(0);
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0 && next_ >= count_; });
    body_ = nullptr;
    count_ = 0;
    if (const std::exception_ptr failure = std::exchange(failure_, nullptr)) {
        lock.unlock();
        std::rethrow_exception(failure);
    }
}

} // namespace ls
