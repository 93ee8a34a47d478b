// Worker threads with a bounded queue; see worker_pool.h.
#include "server/worker_pool.h"

#include "core/thread_name.h"

namespace ls::server {

WorkerPool::WorkerPool(const std::string& name, unsigned threads, size_t maxQueued)
    : maxQueued_(maxQueued) {
    for (unsigned i = 0; i < threads; ++i) {
        threads_.emplace_back([this, name, i] {
            nameThisThread(name + "-" + std::to_string(i));
            loop();
        });
    }
}

WorkerPool::~WorkerPool() {
    stop();
}

bool WorkerPool::post(std::function<void()> task) {
    {
        std::lock_guard lock(mutex_);
        if (stopping_ || tasks_.size() >= maxQueued_) {
            return false;
        }
        tasks_.push_back(std::move(task));
    }
    wake_.notify_one();
    return true;
}

void WorkerPool::stop() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : threads_) {
        if (t.joinable()) {
            t.join();
        }
    }
}

void WorkerPool::loop() {
    for (;;) {
        std::function<void()> task;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stopping_ || !tasks_.empty(); });
            if (tasks_.empty()) {
                return; // stopping, and nothing left to run
            }
            task = std::move(tasks_.front());
            tasks_.pop_front();
        }
        task();
    }
}

} // namespace ls::server
