#include "elas/driver/frame_pipeline.hpp"

#include <array>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include <sys/resource.h>

namespace elas::driver {
namespace {

enum class State { kSupport, kSupported, kHost, kHosted, kDense, kDone };

struct Slot {
  std::size_t index = 0;
  int pair = 0;
  StereoFrame frame;
  PipelineInputs in;
  FrameJob job;
  State state = State::kSupport;  // guarded by the pipeline's mutex once host threads run
  FrameTimeline timeline;
  std::exception_ptr error;
};

using Clock = std::chrono::steady_clock;

// Page faults of the calling thread so far (-1 if the OS does not say).
long thread_faults() {
#ifdef RUSAGE_THREAD
  rusage u{};
  if (getrusage(RUSAGE_THREAD, &u) == 0) return u.ru_minflt + u.ru_majflt;
#endif
  return -1;
}

// The host threads: run a frame's host stages, then mark it (under the
// shared mutex) and wake the hardware thread.
class HostThreads {
 public:
  HostThreads(int n, std::mutex& mu, std::condition_variable& changed, const PipelineParams& params,
              Clock::time_point origin)
      : mu_(mu), changed_(changed), params_(params), origin_(origin) {
    for (int i = 0; i < n; ++i) threads_.emplace_back([this, i] { work(i); });
  }
  ~HostThreads() {
    {
      std::lock_guard<std::mutex> l(mu_);
      stop_ = true;
    }
    work_cv_.notify_all();
    for (auto& t : threads_) t.join();
  }
  // Call with the mutex held.
  void submit(Slot* s) {
    s->state = State::kHost;
    queue_.push_back(s);
    ++busy_;
    work_cv_.notify_one();
  }
  int busy() const { return busy_; }  // with the mutex held
  int size() const { return static_cast<int>(threads_.size()); }
  // Every thread runs `warm` once before its next frame (call with the
  // mutex not held). Its error is the next frame's error on that thread.
  void warm(std::function<void()> warm) {
    {
      std::lock_guard<std::mutex> l(mu_);
      warm_ = std::move(warm);
      warmed_.assign(threads_.size(), false);
    }
    work_cv_.notify_all();
  }

 private:
  double ms(Clock::time_point t) const { return std::chrono::duration<double, std::milli>(t - origin_).count(); }
  void work(int id) {
    std::unique_lock<std::mutex> l(mu_);
    std::exception_ptr warm_error;
    for (;;) {
      const auto cold = [&] { return warm_ && !warmed_[static_cast<std::size_t>(id)]; };
      work_cv_.wait(l, [&] { return stop_ || !queue_.empty() || cold(); });
      if (stop_) return;  // queued frames are dropped: the run is over
      if (cold()) {
        const std::function<void()> warm = warm_;
        warmed_[static_cast<std::size_t>(id)] = true;
        l.unlock();
        try {
          warm();
        } catch (...) {
          warm_error = std::current_exception();
        }
        l.lock();
        continue;
      }
      Slot* s = queue_.front();
      queue_.pop_front();
      l.unlock();
      const long f0 = thread_faults();
      const auto t0 = Clock::now();
      std::exception_ptr err = warm_error;
      warm_error = nullptr;
      if (!err) {
        try {
          ElasDriver::host_stages(s->job, s->in, params_);
        } catch (...) {
          err = std::current_exception();
        }
      }
      const auto t1 = Clock::now();
      const long f1 = thread_faults();
      l.lock();
      s->timeline.host_start = ms(t0);
      s->timeline.host_end = ms(t1);
      s->timeline.host_thread = id;
      s->timeline.host_faults = f0 >= 0 && f1 >= 0 ? f1 - f0 : -1;
      s->error = err;
      s->state = State::kHosted;
      --busy_;
      changed_.notify_all();
    }
  }
  std::mutex& mu_;
  std::condition_variable& changed_;
  std::condition_variable work_cv_;
  const PipelineParams& params_;
  Clock::time_point origin_;
  std::deque<Slot*> queue_;
  std::function<void()> warm_;
  std::vector<bool> warmed_;
  std::vector<std::thread> threads_;
  int busy_ = 0;
  bool stop_ = false;
};

// A pass in flight on the hardware.
struct Pass {
  Slot* slot;
  bool support;
  std::uint64_t deadline_ns;
};

}  // namespace

FramePipeline::FramePipeline(std::vector<ElasDriver*> drivers, PipelineInputs in_template, PipelineOptions options)
    : drivers_(std::move(drivers)), in_template_(std::move(in_template)), options_(options) {
  if (drivers_.empty() || drivers_.size() > 2) throw HardwareError("pipeline: 1 or 2 accelerator pairs");
  if (options_.host_threads < 1 || options_.host_threads > 2) throw HardwareError("pipeline: 1 or 2 host threads");
  for (ElasDriver* d : drivers_)
    if (&d->platform() != &drivers_.front()->platform())
      throw HardwareError("pipeline: every pair must be on one platform");
}

void FramePipeline::run(const std::function<bool(StereoFrame&)>& next,
                        const std::function<void(PipelinedFrame&&)>& done) {
  failed_.reset();
  Platform& plat = drivers_.front()->platform();
  const PipelineParams& params = drivers_.front()->params();
  const int pairs = static_cast<int>(drivers_.size());
  const std::size_t window = static_cast<std::size_t>(2 * pairs + options_.host_threads + 1);
  const Clock::time_point origin = Clock::now();
  auto now_ms = [origin] { return std::chrono::duration<double, std::milli>(Clock::now() - origin).count(); };

  std::mutex mu;
  std::condition_variable changed;
  std::deque<std::unique_ptr<Slot>> flight;  // in input order
  std::vector<Slot*> support_busy(pairs, nullptr), dense_busy(pairs, nullptr);
  std::vector<std::array<bool, 2>> set_busy(pairs, {false, false});
  std::size_t k = 0;
  bool exhausted = false, reserved = false;
  std::size_t current = 0;  // the frame a step is working on (failed_frame)

  auto free_set = [&](int p) { return set_busy[p][0] ? (set_busy[p][1] ? -1 : 1) : 0; };
  auto state = [&](const Slot* s) {
    std::lock_guard<std::mutex> l(mu);
    return s->state;
  };

  try {
    // Each frame's host stages on its host thread alone: the host threads
    // are the cores, so H4 is not split by rows as well (that would start
    // threads every frame, each with cold scratch). The results are the
    // same for any split.
    PipelineParams host_params = params;
    host_params.threads = 1;
    HostThreads host(options_.host_threads, mu, changed, host_params, origin);
    try {
      for (;;) {
        bool progress = true;
        while (progress) {
          progress = false;
          // A host stage's error is its frame's error, at once.
          for (auto& s : flight)
            if (state(s.get()) == State::kHosted && s->error) {
              current = s->index;
              std::rethrow_exception(s->error);
            }
          // Results in order.
          while (!flight.empty()) {
            Slot* s = flight.front().get();
            if (state(s) != State::kDone) break;
            PipelinedFrame out;
            out.index = s->index;
            out.name = s->frame.name;
            out.result = {std::move(s->job.res), std::move(s->job.stats)};
            out.timeline = s->timeline;
            flight.pop_front();
            done(std::move(out));
            progress = true;
          }
          // The next frame's support pass, on pair k mod P.
          const int p = static_cast<int>(k % static_cast<std::size_t>(pairs));
          if (!exhausted && flight.size() < window && !support_busy[p] && free_set(p) >= 0) {
            auto s = std::make_unique<Slot>();
            s->index = k;
            s->pair = p;
            current = k;
            if (!next(s->frame)) {
              exhausted = true;
            } else {
              if (!reserved) {
                // Every buffer of both sets now: a pool too small is
                // reported before any pass starts. The CPU-side storage of
                // every frame a pair can have in flight, and each host
                // thread's scratch (warmed on that thread while the first
                // support pass runs).
                const int w = s->frame.left.width, h = s->frame.left.height;
                const int per_pair = static_cast<int>((window + static_cast<std::size_t>(pairs) - 1) / static_cast<std::size_t>(pairs));
                for (ElasDriver* d : drivers_) {
                  d->reserve(w, h, 2);
                  d->prepare_host(w, h, per_pair);
                }
                const ElasDriver* d0 = drivers_.front();
                host.warm([d0, w, h] { d0->prepare_host_thread(w, h); });
                reserved = true;
              }
              const int set = free_set(p);
              s->in = in_template_;
              s->in.left = &s->frame.left;
              s->in.right = &s->frame.right;
              s->timeline.pair = p;
              s->timeline.support_start = now_ms();
              s->job = drivers_[p]->start_support(s->frame.left, s->frame.right, set);
              set_busy[p][set] = true;
              support_busy[p] = s.get();
              flight.push_back(std::move(s));
              ++k;
            }
            progress = true;
          }
          // Dense passes in input order per pair, once a frame's host
          // stages are done.
          for (int q = 0; q < pairs; ++q) {
            if (dense_busy[q] || free_set(q) < 0) continue;
            Slot* first = nullptr;
            for (auto& s : flight)
              if (s->pair == q && state(s.get()) != State::kDense && state(s.get()) != State::kDone) {
                first = s.get();
                break;
              }
            if (!first || state(first) != State::kHosted) continue;
            current = first->index;
            const int set = free_set(q);
            first->timeline.dense_start = now_ms();
            drivers_[q]->start_dense(first->job, set);
            set_busy[q][set] = true;
            {
              std::lock_guard<std::mutex> l(mu);
              first->state = State::kDense;
            }
            dense_busy[q] = first;
            progress = true;
          }
          // Host stages of supported frames, oldest first.
          {
            std::lock_guard<std::mutex> l(mu);
            for (auto& s : flight)
              if (s->state == State::kSupported && host.busy() < host.size()) {
                host.submit(s.get());
                progress = true;
              }
          }
        }
        if (flight.empty() && exhausted) break;

        // Wait for the next event: a pass's interrupt, or a host thread.
        std::vector<Pass> passes;
        std::vector<std::string> lines;
        for (int q = 0; q < pairs; ++q) {
          const auto timeout_ns = static_cast<std::uint64_t>(drivers_[q]->options().timeout.count()) * 1000;
          if (Slot* s = support_busy[q]) {
            passes.push_back({s, true, s->job.support_t0 + timeout_ns});
            lines.push_back(drivers_[q]->support_irq());
          }
          if (Slot* s = dense_busy[q]) {
            passes.push_back({s, false, s->job.dense_t0 + timeout_ns});
            lines.push_back(drivers_[q]->dense_irq());
          }
        }
        if (passes.empty()) {
          std::unique_lock<std::mutex> l(mu);
          changed.wait(l, [&] {
            for (auto& s : flight)
              if (s->state == State::kHosted) return true;
            return host.busy() == 0;
          });
          continue;
        }
        std::uint64_t deadline = passes.front().deadline_ns;
        for (const Pass& x : passes) deadline = std::min(deadline, x.deadline_ns);
        const std::uint64_t now = plat.now_ns();
        // Rounded up: a wait that ends short of the deadline would find it
        // not passed and wait 0 again without the platform's time moving.
        auto wait = std::chrono::microseconds(now >= deadline ? 0 : (deadline - now + 999) / 1000);
        bool hosts_running;
        {
          std::lock_guard<std::mutex> l(mu);
          hosts_running = host.busy() > 0;
        }
        if (hosts_running) wait = std::min(wait, options_.slice);
        const int fired = plat.wait_any(lines, wait);
        if (fired < 0) {
          const std::uint64_t t = plat.now_ns();
          for (const Pass& x : passes)
            if (t >= x.deadline_ns) {
              current = x.slot->index;
              drivers_[x.slot->pair]->pass_timed_out(x.support);
            }
          continue;
        }
        const Pass& x = passes[static_cast<std::size_t>(fired)];
        Slot* s = x.slot;
        current = s->index;
        ElasDriver& d = *drivers_[s->pair];
        if (x.support) {
          d.finish_support(s->job);
          s->timeline.support_end = now_ms();
          set_busy[s->pair][s->job.support_set] = false;
          support_busy[s->pair] = nullptr;
          std::lock_guard<std::mutex> l(mu);
          s->state = State::kSupported;
        } else {
          d.finish_dense(s->job);
          s->timeline.dense_end = now_ms();
          set_busy[s->pair][s->job.dense_set] = false;
          dense_busy[s->pair] = nullptr;
          std::lock_guard<std::mutex> l(mu);
          s->state = State::kDone;
        }
      }
    } catch (...) {
      failed_ = current;
      throw;  // ~HostThreads joins the host threads first
    }
  } catch (...) {
    for (ElasDriver* d : drivers_) {
      try {
        d->recover();
      } catch (...) {
      }
    }
    wall_ms_ = now_ms();
    throw;
  }
  wall_ms_ = now_ms();
}

}  // namespace elas::driver
