#include "stability/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace stride::stability {

int resolvedThreads(int threads) {
    if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
    return std::max(1, threads);
}

void parallelFor(std::size_t count, int threads,
                 const std::function<void(int worker, std::size_t index)>& job) {
    if (count == 0) return;
    const int n = static_cast<int>(std::min<std::size_t>(count, resolvedThreads(threads)));
    std::vector<std::exception_ptr> errors(count);
    std::atomic<std::size_t> next{0};
    auto work = [&](int worker) {
        for (std::size_t i = next++; i < count; i = next++) {
            try {
                job(worker, i);
            } catch (...) {
                errors[i] = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(n - 1);
    for (int w = 1; w < n; ++w) {
        try {
            pool.emplace_back(work, w);
        } catch (const std::system_error&) {
            break;  // no more threads to be had: the ones running share the jobs
        }
    }
    work(0);  // the calling thread is worker 0
    for (auto& t : pool) t.join();
    for (auto& e : errors)
        if (e) std::rethrow_exception(e);
}

}  // namespace stride::stability
