#include "optimize/mpi_evaluator.h"

#include <algorithm>
#include <time.h>
#include <unistd.h>

#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "optimize/runner_evaluator.h"

namespace stride {

namespace {

using Clock = std::chrono::steady_clock;

// Tags of the messages between a leader and its workers. The payloads are
// packed bytes (Packer): all ranks run the same binary on machines of one
// architecture, and doubles travel as their exact bytes.
enum Tag : int {
    kJob = 1,     // leader -> worker: part, dimension, part-name count, cost scales
    kReady = 2,   // worker -> leader: capacity (threads), error text ("" when ready)
    kTask = 3,    // leader -> worker: batch, index, x
    kResult = 4,  // worker -> leader: batch, index, Evaluation, seconds queued, seconds and CPU
                  // seconds of the evaluation, error text
    kEndJob = 5,  // leader -> worker: the part is over
    kQuit = 6,    // leader -> worker: the job is over
};

class Packer {
public:
    template <class T>
    void put(const T& v) {
        const char* p = reinterpret_cast<const char*>(&v);
        bytes_.insert(bytes_.end(), p, p + sizeof v);
    }
    void putDoubles(const std::vector<double>& v) {
        put<std::uint64_t>(v.size());
        const char* p = reinterpret_cast<const char*>(v.data());
        bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(double));
    }
    void putString(const std::string& s) {
        put<std::uint64_t>(s.size());
        bytes_.insert(bytes_.end(), s.begin(), s.end());
    }
    const std::vector<char>& bytes() const { return bytes_; }

private:
    std::vector<char> bytes_;
};

class Unpacker {
public:
    explicit Unpacker(const std::vector<char>& bytes) : bytes_(bytes) {}
    template <class T>
    T get() {
        T v;
        take(&v, sizeof v);
        return v;
    }
    std::vector<double> getDoubles() {
        std::vector<double> v(get<std::uint64_t>());
        take(v.data(), v.size() * sizeof(double));
        return v;
    }
    std::string getString() {
        std::string s(get<std::uint64_t>(), '\0');
        take(s.data(), s.size());
        return s;
    }

private:
    void take(void* to, std::size_t n) {
        if (pos_ + n > bytes_.size())
            throw std::runtime_error("MPI: a message from another rank is truncated");
        if (n) std::memcpy(to, bytes_.data() + pos_, n);
        pos_ += n;
    }
    const std::vector<char>& bytes_;
    std::size_t pos_ = 0;
};

void send(MPI_Comm comm, int to, Tag tag, const Packer& p = Packer()) {
    MPI_Send(p.bytes().data(), static_cast<int>(p.bytes().size()), MPI_BYTE, to, tag, comm);
}

}  // namespace

// Messages sent without waiting. A blocking MPI_Send of more than a few
// hundred bytes (a candidate) over shared memory spins until the receiver
// polls (about 1 ms of CPU each, measured), which the evaluations would pay.
class Outbox {
public:
    explicit Outbox(MPI_Comm comm) : comm_(comm) {}
    ~Outbox() {
        if (abandoned_) {
            // The run failed and is being aborted: a receiver may be gone, so
            // do not wait; the buffers stay alive for MPI until the end.
            new std::deque<Pending>(std::move(pending_));
            return;
        }
        flush();
    }
    Outbox(const Outbox&) = delete;
    Outbox& operator=(const Outbox&) = delete;

    void post(int to, int tag, const std::vector<char>& bytes = {}) {
        pending_.push_back({MPI_REQUEST_NULL, bytes});
        Pending& m = pending_.back();
        MPI_Isend(m.bytes.data(), static_cast<int>(m.bytes.size()), MPI_BYTE, to, tag, comm_, &m.request);
    }
    // Forget the sends that have completed.
    void reap() {
        for (auto it = pending_.begin(); it != pending_.end();) {
            int done = 0;
            MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
            it = done ? pending_.erase(it) : std::next(it);
        }
    }
    void flush() {
        for (auto& m : pending_) MPI_Wait(&m.request, MPI_STATUS_IGNORE);
        pending_.clear();
    }
    void abandon() { abandoned_ = true; }

private:
    struct Pending {
        MPI_Request request;
        std::vector<char> bytes;
    };
    MPI_Comm comm_;
    std::deque<Pending> pending_;
    bool abandoned_ = false;
};

namespace {

struct Message {
    int source = -1;
    int tag = -1;
    std::vector<char> bytes;
};

// A waiting message from `source` (MPI_ANY_SOURCE), if there is one.
bool receiveIfAny(MPI_Comm comm, int source, Message& m) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(source, MPI_ANY_TAG, comm, &flag, &status);
    if (!flag) return false;
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    m.source = status.MPI_SOURCE;
    m.tag = status.MPI_TAG;
    m.bytes.resize(static_cast<std::size_t>(count));
    MPI_Recv(m.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, comm, MPI_STATUS_IGNORE);
    return true;
}

// Sleep between polls: short after activity (latency), growing to `cap` when
// idle (no core spent on waiting). Each poll costs some microseconds of CPU
// (MPI's progress engine on cold caches), so a rank that has work queued
// polls seldom: a message it is waiting for cannot make it idle.
class Backoff {
public:
    static constexpr std::chrono::microseconds kShort{1000};  // something may be waiting on us
    static constexpr std::chrono::microseconds kLong{5000};   // everyone has work queued
    std::chrono::microseconds next(std::chrono::microseconds cap = kShort) {
        const auto d = std::min(delay_, cap);
        delay_ = std::min(delay_ * 2, cap);
        return d;
    }
    void reset() { delay_ = std::chrono::microseconds(20); }

private:
    std::chrono::microseconds delay_{20};
};

// A test hook (never documented for users): STRIDE_TEST_MPI_FAULT=exit:R:B or
// hang:R:B makes world rank R exit (as a crash would) or stop answering when
// its first candidate of batch B arrives, so the tests can see how a run ends.
struct Fault {
    enum Kind { None, Exit, Hang } kind = None;
    int rank = -1;
    std::uint64_t batch = 0;
};

Fault faultFromEnvironment() {
    Fault f;
    const char* v = std::getenv("STRIDE_TEST_MPI_FAULT");
    if (!v) return f;
    char kind[8] = {0};
    unsigned long batch = 0;
    if (std::sscanf(v, "%7[a-z]:%d:%lu", kind, &f.rank, &batch) != 3) return f;
    f.batch = batch;
    if (std::strcmp(kind, "exit") == 0) f.kind = Fault::Exit;
    if (std::strcmp(kind, "hang") == 0) f.kind = Fault::Hang;
    return f;
}

double threadCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

// Threads that each own a RunnerEvaluator and take queued candidates as they
// come; the thread that calls MPI queues work and collects results without
// blocking on either.
class LocalEvaluators {
public:
    struct Done {
        std::uint64_t batch = 0;
        std::size_t index = 0;
        Evaluation evaluation;
        double queuedSeconds = 0;  // from its arrival to its start (it waited for a thread)
        double seconds = 0;        // wall time of the evaluation
        double cpuSeconds = 0;     // CPU time of its thread
        bool failed = false;
        std::string error;
    };

    LocalEvaluators(const Experiment& e, int threads) {
        for (int i = 0; i < std::max(1, threads); ++i)
            evaluators_.push_back(std::make_unique<RunnerEvaluator>(e));
        partNames_ = evaluators_.front()->partNames();
        for (auto& ev : evaluators_) workers_.emplace_back([this, p = ev.get()] { work(*p); });
    }
    ~LocalEvaluators() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stopping_ = true;
        }
        taskReady_.notify_all();
        for (auto& t : workers_) t.join();
    }
    int threads() const { return static_cast<int>(evaluators_.size()); }
    const std::vector<std::string>& partNames() const { return partNames_; }

    void push(std::uint64_t batch, std::size_t index, std::vector<double> x) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            tasks_.push_back({batch, index, std::move(x), Clock::now()});
        }
        taskReady_.notify_one();
    }
    bool pop(Done& d) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (done_.empty()) return false;
        d = std::move(done_.front());
        done_.pop_front();
        return true;
    }
    void waitFor(std::chrono::microseconds d) {
        std::unique_lock<std::mutex> lock(mutex_);
        resultReady_.wait_for(lock, d, [this] { return !done_.empty(); });
    }

private:
    struct Task {
        std::uint64_t batch;
        std::size_t index;
        std::vector<double> x;
        Clock::time_point queued;
    };

    void work(CandidateEvaluator& evaluator) {
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            taskReady_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
            if (stopping_) return;
            Task t = std::move(tasks_.front());
            tasks_.pop_front();
            lock.unlock();
            Done d;
            d.batch = t.batch;
            d.index = t.index;
            const auto start = Clock::now();
            d.queuedSeconds = std::chrono::duration<double>(start - t.queued).count();
            const double cpuStart = threadCpuSeconds();
            try {
                d.evaluation = evaluator.evaluate(t.x);
            } catch (const std::exception& ex) {
                d.failed = true;
                d.error = ex.what();
            } catch (...) {
                d.failed = true;
                d.error = "unknown error";
            }
            d.seconds = std::chrono::duration<double>(Clock::now() - start).count();
            d.cpuSeconds = threadCpuSeconds() - cpuStart;
            lock.lock();
            done_.push_back(std::move(d));
            resultReady_.notify_one();
        }
    }

    std::vector<std::unique_ptr<RunnerEvaluator>> evaluators_;
    std::vector<std::string> partNames_;
    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable taskReady_, resultReady_;
    std::deque<Task> tasks_;
    std::deque<Done> done_;
    bool stopping_ = false;
};

// --- the leader ---

MpiBatchEvaluator::MpiBatchEvaluator(MPI_Comm comm, std::size_t part, const Experiment& e, int threads,
                                     double timeoutSeconds, const std::atomic<bool>& interrupt, bool quiet)
    : comm_(comm), timeoutSeconds_(timeoutSeconds), interrupt_(interrupt), quiet_(quiet) {
    MPI_Comm_size(comm_, &size_);
    outbox_ = std::make_unique<Outbox>(comm_);
    local_ = std::make_unique<LocalEvaluators>(e, threads);
    partNames_ = local_->partNames();
    capacity_.assign(static_cast<std::size_t>(size_), 0);
    capacity_[0] = local_->threads();
    Packer job;
    job.put<std::uint64_t>(part);
    job.put<std::uint64_t>(e.dimension());
    job.put<std::uint64_t>(partNames_.size());
    job.putDoubles(e.costScales);
    // The bounds too: the bound rule (optimize_job.h) widens them between runs of a part.
    std::vector<double> lower, upper;
    for (const auto& v : e.variables.variables()) {
        lower.push_back(v.lower);
        upper.push_back(v.upper);
    }
    job.putDoubles(lower);
    job.putDoubles(upper);
    for (int r = 1; r < size_; ++r) outbox_->post(r, kJob, job.bytes());
    // Every worker answers, ready or not; the first error is reported.
    std::string error;
    int answered = 1;
    Backoff backoff;
    Message m;
    const auto start = Clock::now();
    // Starting loads the files and builds a System per thread, which under a
    // sanitizer or a loaded machine takes far longer than one candidate: the
    // candidate timeout alone would call a slow start a hang.
    const double startTimeout = std::max(timeoutSeconds_, 120.0);
    while (answered < size_) {
        if (receiveIfAny(comm_, MPI_ANY_SOURCE, m)) {
            if (m.tag != kReady) throw std::logic_error("MPI: unexpected message while starting a part");
            Unpacker u(m.bytes);
            capacity_[static_cast<std::size_t>(m.source)] = u.get<int>();
            const std::string err = u.getString();
            if (!err.empty() && error.empty()) error = "rank " + std::to_string(m.source) + ": " + err;
            ++answered;
            backoff.reset();
            continue;
        }
        if (std::chrono::duration<double>(Clock::now() - start).count() > startTimeout) {
            failed_ = true;
            throw std::runtime_error("MPI: " + std::to_string(size_ - answered) +
                                     " rank(s) did not start the optimization within " +
                                     std::to_string(static_cast<long>(startTimeout)) + " s");
        }
        std::this_thread::sleep_for(backoff.next());
    }
    if (!error.empty()) {
        failed_ = true;
        throw std::runtime_error(error);
    }
}

MpiBatchEvaluator::~MpiBatchEvaluator() {
    if (failed_) {
        outbox_->abandon();
    } else {
        for (int r = 1; r < size_; ++r) outbox_->post(r, kEndJob);
        outbox_->flush();
    }
    if (!quiet_ && !failed_ && stats_.batches > 0) {
        const double b = static_cast<double>(stats_.batches);
        const double remote = static_cast<double>(std::max<std::int64_t>(1, stats_.remoteCandidates));
        // Slots busy: the share of (slots x batch time) spent evaluating; the
        // rest is communication and the wait for a batch's last candidate.
        const double busy = stats_.evaluationSeconds / (concurrency() * std::max(1e-9, stats_.batchSeconds));
        std::fprintf(
            stderr,
            "mpi: %d ranks, %lld batches, %lld candidates on other ranks and %lld here; "
            "per batch %.1f ms (and %.1f ms between batches) of which %.3f ms (%.3f ms of CPU) in MPI calls "
            "here; per remote candidate "
            "%.3f ms round trip beyond its evaluation; %d slots %.1f %% busy; evaluations "
            "got %.0f %% of a core, %.2f ms of CPU each; %.0f MPI calls per batch\n",
            size_, static_cast<long long>(stats_.batches), static_cast<long long>(stats_.remoteCandidates),
            static_cast<long long>(stats_.localCandidates), 1e3 * stats_.batchSeconds / b,
            1e3 * stats_.betweenBatchSeconds / std::max(1.0, b - 1), 1e3 * stats_.mpiCallSeconds / b,
            1e3 * stats_.mpiCallCpuSeconds / b, 1e3 * stats_.remoteOverheadSeconds / remote, concurrency(),
            100 * busy, 100 * stats_.evaluationCpuSeconds / std::max(1e-9, stats_.evaluationSeconds),
            1e3 * stats_.evaluationCpuSeconds /
                static_cast<double>(
                    std::max<std::int64_t>(1, stats_.localCandidates + stats_.remoteCandidates)),
            static_cast<double>(stats_.mpiCalls) / b);
    }
}

int MpiBatchEvaluator::concurrency() const {
    int n = 0;
    for (int c : capacity_) n += c;
    return n;
}

void MpiBatchEvaluator::evaluate(const std::vector<std::vector<double>>& xs, std::vector<Evaluation>& out) {
    const auto batchStart = Clock::now();
    if (lastBatchEnd_)
        stats_.betweenBatchSeconds += std::chrono::duration<double>(batchStart - *lastBatchEnd_).count();
    const std::uint64_t batch = ++batch_;
    const std::size_t n = xs.size();
    out.assign(n, Evaluation{});
    std::vector<std::string> errors(n);
    std::vector<bool> failed(n, false);
    std::vector<std::vector<InFlight>> inFlight(static_cast<std::size_t>(size_));
    std::size_t next = 0, done = 0;
    int localBusy = 0;
    const int slots = concurrency();
    Backoff backoff;
    Message m;
    LocalEvaluators::Done d;
    double mpiSeconds = 0;
    // Wall time in MPI calls is latency (a call may yield the core to the
    // evaluations); its CPU time is what the calls take from them.
    auto timed = [&mpiSeconds, this](auto&& f) {
        ++stats_.mpiCalls;
        const auto t0 = Clock::now();
        const double cpu0 = threadCpuSeconds();
        auto r = f();
        stats_.mpiCallCpuSeconds += threadCpuSeconds() - cpu0;
        mpiSeconds += std::chrono::duration<double>(Clock::now() - t0).count();
        return r;
    };

    while (done < n) {
        bool progressed = false;
        // Hand out the next candidates: to the other ranks first (their
        // messages take a moment), then to this rank's threads. While more
        // candidates are left than there are slots, every rank also gets one
        // beyond its threads, queued, so that a thread that finishes starts
        // the next candidate at once instead of after a round trip to rank 0;
        // near the end of the batch none is queued, so that no candidate waits
        // behind another while a slot elsewhere is free.
        const auto limit = [&](int r) {
            return capacity_[static_cast<std::size_t>(r)] +
                   (n - next > static_cast<std::size_t>(slots) ? 1 : 0);
        };
        for (int r = 1; r < size_ && next < n; ++r) {
            auto& held = inFlight[static_cast<std::size_t>(r)];
            while (static_cast<int>(held.size()) < limit(r) && next < n) {
                Packer task;
                task.put<std::uint64_t>(batch);
                task.put<std::uint64_t>(next);
                task.putDoubles(xs[next]);
                timed([&] {
                    outbox_->post(r, kTask, task.bytes());
                    return 0;
                });
                held.push_back({next, Clock::now()});
                ++next;
                ++stats_.remoteCandidates;
                progressed = true;
            }
        }
        while (localBusy < limit(0) && next < n) {
            local_->push(batch, next, xs[next]);
            ++next;
            ++localBusy;
            ++stats_.localCandidates;
            progressed = true;
        }
        while (local_->pop(d)) {
            stats_.evaluationSeconds += d.seconds;
            stats_.evaluationCpuSeconds += d.cpuSeconds;
            out[d.index] = std::move(d.evaluation);
            failed[d.index] = d.failed;
            errors[d.index] = d.error;
            --localBusy;
            ++done;
            progressed = true;
        }
        timed([&] {
            outbox_->reap();
            return 0;
        });
        while (timed([&] { return receiveIfAny(comm_, MPI_ANY_SOURCE, m); })) {
            if (m.tag != kResult) throw std::logic_error("MPI: unexpected message during a batch");
            const auto received = Clock::now();
            Unpacker u(m.bytes);
            const auto resultBatch = u.get<std::uint64_t>();
            const auto index = static_cast<std::size_t>(u.get<std::uint64_t>());
            Evaluation ev;
            ev.status = u.get<int>();
            ev.cost = u.get<double>();
            ev.parts = u.getDoubles();
            ev.equalities = u.getDoubles();
            ev.inequalities = u.getDoubles();
            ev.penalty = u.get<double>();
            const double queuedSeconds = u.get<double>();
            const double seconds = u.get<double>();
            const double cpuSeconds = u.get<double>();
            const std::string error = u.getString();
            auto& held = inFlight[static_cast<std::size_t>(m.source)];
            auto it = held.begin();
            while (it != held.end() && it->index != index) ++it;
            if (resultBatch != batch || index >= n || it == held.end())
                throw std::logic_error("MPI: rank " + std::to_string(m.source) +
                                       " returned a candidate it was not sent");
            stats_.evaluationSeconds += seconds;
            stats_.evaluationCpuSeconds += cpuSeconds;
            const double roundTrip = std::chrono::duration<double>(received - it->sent).count();
            stats_.remoteOverheadSeconds += std::max(0.0, roundTrip - queuedSeconds - seconds);
            held.erase(it);
            out[index] = std::move(ev);
            failed[index] = !error.empty();
            errors[index] = error.empty() ? "" : "rank " + std::to_string(m.source) + ": " + error;
            ++done;
            progressed = true;
        }
        if (progressed) {
            backoff.reset();
            continue;
        }
        // Nothing moved: check on the ranks that hold candidates, then wait.
        const auto now = Clock::now();
        for (int r = 1; r < size_; ++r)
            for (const auto& s : inFlight[static_cast<std::size_t>(r)])
                if (std::chrono::duration<double>(now - s.sent).count() > timeoutSeconds_) {
                    failed_ = true;
                    throw std::runtime_error("MPI: rank " + std::to_string(r) +
                                             " has not returned candidate " + std::to_string(s.index) +
                                             " of batch " + std::to_string(batch) + " within " +
                                             std::to_string(static_cast<long>(timeoutSeconds_)) +
                                             " s (a hung or lost rank; --rank-timeout sets the limit)");
                }
        if (interrupt_.load()) {
            // Under mpirun a signal reaches every rank (mpirun sends one when
            // a rank died, and kills this one soon after), so the other ranks'
            // candidates will not come back: say so at once.
            std::string holders;
            for (int r = 1; r < size_; ++r)
                if (!inFlight[static_cast<std::size_t>(r)].empty())
                    holders += (holders.empty() ? "" : ", ") + std::to_string(r);
            if (!holders.empty()) {
                failed_ = true;
                throw std::runtime_error("interrupted by a signal while rank(s) " + holders +
                                         " held candidates of batch " + std::to_string(batch) +
                                         " (the job was cancelled, or mpirun ended it because a rank died)");
            }
        }
        // Local results wake the wait at once; remote ones are polled for,
        // seldom while every rank still has a candidate queued behind the
        // one it evaluates (its result only refills the queue) or while no
        // other rank holds any.
        bool waitingOnRemote = false;
        for (int r = 1; r < size_; ++r) {
            const auto held = inFlight[static_cast<std::size_t>(r)].size();
            if (held > 0 && static_cast<int>(held) <= capacity_[static_cast<std::size_t>(r)])
                waitingOnRemote = true;
        }
        local_->waitFor(backoff.next(waitingOnRemote ? Backoff::kShort : Backoff::kLong));
    }
    ++stats_.batches;
    stats_.mpiCallSeconds += mpiSeconds;
    lastBatchEnd_ = Clock::now();
    stats_.batchSeconds += std::chrono::duration<double>(*lastBatchEnd_ - batchStart).count();
    // The lowest index, so the error reported does not depend on timing.
    for (std::size_t i = 0; i < n; ++i)
        if (failed[i]) throw std::runtime_error(errors[i]);
}

void releaseMpiWorkers(MPI_Comm comm) {
    int size = 1;
    MPI_Comm_size(comm, &size);
    for (int r = 1; r < size; ++r) send(comm, r, kQuit);
}

// --- a worker ---

void serveMpiLeader(MPI_Comm comm, std::vector<JobPart>& parts, int threads) {
    int worldRank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &worldRank);
    const Fault fault = faultFromEnvironment();
    std::unique_ptr<LocalEvaluators> local;
    Backoff backoff;
    Message m;
    LocalEvaluators::Done d;
    int held = 0;  // candidates received and not yet answered
    Outbox outbox(comm);
    try {
        for (;;) {
            outbox.reap();
            bool progressed = false;
            while (receiveIfAny(comm, 0, m)) {
                progressed = true;
                Unpacker u(m.bytes);
                if (m.tag == kQuit) return;
                if (m.tag == kEndJob) {
                    local.reset();
                    held = 0;
                } else if (m.tag == kJob) {
                    local.reset();
                    held = 0;
                    std::string error;
                    try {
                        const auto part = static_cast<std::size_t>(u.get<std::uint64_t>());
                        const auto dimension = u.get<std::uint64_t>();
                        const auto partNames = u.get<std::uint64_t>();
                        if (part >= parts.size())
                            throw std::runtime_error("the leader started optimization " +
                                                     std::to_string(part) + " of " +
                                                     std::to_string(parts.size()));
                        Experiment& e = parts[part].experiment;
                        e.costScales = u.getDoubles();
                        const std::vector<double> lower = u.getDoubles(), upper = u.getDoubles();
                        if (lower.size() != e.dimension() || upper.size() != e.dimension())
                            throw std::runtime_error("this rank read another problem from " + e.file +
                                                     " (are all ranks given the same files?)");
                        for (std::size_t i = 0; i < lower.size(); ++i) e.variables.setBounds(i, lower[i], upper[i]);
                        local = std::make_unique<LocalEvaluators>(e, threads);
                        if (dimension != e.dimension() || partNames != local->partNames().size())
                            throw std::runtime_error("this rank read another problem from " + e.file +
                                                     " (are all ranks given the same files?)");
                    } catch (const std::exception& ex) {
                        local.reset();
                        error = ex.what();
                    }
                    Packer ready;
                    ready.put<int>(local ? local->threads() : 0);
                    ready.putString(error);
                    outbox.post(0, kReady, ready.bytes());
                } else if (m.tag == kTask) {
                    const auto batch = u.get<std::uint64_t>();
                    if (fault.kind != Fault::None && fault.rank == worldRank && batch == fault.batch) {
                        if (fault.kind == Fault::Exit) std::_Exit(3);
                        for (;;) ::sleep(1);
                    }
                    const auto index = static_cast<std::size_t>(u.get<std::uint64_t>());
                    if (!local) throw std::logic_error("MPI: a candidate arrived before its optimization");
                    local->push(batch, index, u.getDoubles());
                    ++held;
                }
            }
            while (local && local->pop(d)) {
                Packer result;
                result.put<std::uint64_t>(d.batch);
                result.put<std::uint64_t>(d.index);
                result.put<int>(d.evaluation.status);
                result.put<double>(d.evaluation.cost);
                result.putDoubles(d.evaluation.parts);
                result.putDoubles(d.evaluation.equalities);
                result.putDoubles(d.evaluation.inequalities);
                result.put<double>(d.evaluation.penalty);
                result.put<double>(d.queuedSeconds);
                result.put<double>(d.seconds);
                result.put<double>(d.cpuSeconds);
                result.putString(d.failed ? (d.error.empty() ? std::string("failed") : d.error)
                                          : std::string());
                outbox.post(0, kResult, result.bytes());
                --held;
                progressed = true;
            }
            if (progressed) {
                backoff.reset();
                continue;
            }
            // With a candidate queued behind its threads' ones, this rank needs
            // nothing from the leader soon; local results wake the wait at once.
            if (local)
                local->waitFor(backoff.next(held > local->threads() ? Backoff::kLong : Backoff::kShort));
            else
                std::this_thread::sleep_for(backoff.next());
        }
    } catch (...) {
        outbox.abandon();  // the job is about to be aborted: do not wait on the leader
        throw;
    }
}

}  // namespace stride
