// A fixed set of threads that run queued tasks, with a bounded queue. The server keeps two: the
// call workers (--call-threads), which run heavy call handlers (scene parsing, hashing,
// accelerator builds, scene copies) off gRPC's callback threads, so a few such calls cannot freeze
// every other call, health checks included; and the event encoders, which build and send Watch
// events off the scheduler thread, so watchers do not slow rendering.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ls::server {

class WorkerPool {
public:
    // `name` names the threads (top -H, perf), with their index appended.
    WorkerPool(const std::string& name, unsigned threads, size_t maxQueued);
    ~WorkerPool(); // stop()

    // Queues `task`; false when maxQueued tasks wait already or the workers have stopped.
    bool post(std::function<void()> task);
    // Runs what is queued, then joins the threads.
    void stop();

private:
    void loop();

    const size_t maxQueued_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::function<void()>> tasks_;
    bool stopping_ = false;
    std::vector<std::thread> threads_;
};

} // namespace ls::server
