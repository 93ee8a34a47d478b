// A fixed pool of worker threads, each pinned to one core and named "ls-pool-N", running indexed
// work items. The thread that calls parallelFor takes part as thread 0, on the core left free by
// the workers; the pool never changes the affinity of a thread it did not start (a server builds
// its pool on `main`, and every thread started there later would inherit a one-core mask).
// Work is handed out dynamically, but every item writes only its own output slot, so results do
// not depend on which thread ran what.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ls {

class ThreadPool {
public:
    // threads == 0 means one per available core.
    explicit ThreadPool(unsigned threads = 0);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }

    // Runs body(item, threadIndex) for item in [0, count) on all threads (the caller included)
    // and returns when every item is done. threadIndex is in [0, size()). If a body throws, no
    // further items are started; once every running body has returned, the first exception is
    // rethrown here (never while a worker still runs the body).
    void parallelFor(size_t count, const std::function<void(size_t, unsigned)>& body);

private:
    void workerLoop(unsigned index);
    void runItems(unsigned threadIndex);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    const std::function<void(size_t, unsigned)>* body_ = nullptr;
    size_t count_ = 0;
    size_t next_ = 0;
    unsigned busy_ = 0;
    unsigned long generation_ = 0;
    std::exception_ptr failure_; // the first exception a body threw in this parallelFor
    bool stop_ = false;
};

// Pins the calling thread to one core (index modulo the cores the process started with).
void pinCurrentThread(unsigned coreIndex);

} // namespace ls
