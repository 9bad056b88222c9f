// The inference worker pool: a bounded queue of jobs and a few worker threads that gather the
// windows of many requests into one batch (up to max_batch windows, waiting at most
// max_delay_ms for more), run it through the engine once and hand each request its result.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <variant>
#include <vector>

#include "core/stylize/stylizer.h"

namespace motionstyle::server {

struct BatcherOptions {
  int workers = 2;
  int max_batch = 16;    // Windows per forward pass.
  int max_delay_ms = 5;  // How long a batch of several requests waits for more (a lone one does not).
  int max_queue = 64;    // Requests waiting; beyond that, new ones are refused (503).
};

using Clock = std::chrono::steady_clock;

// What happened to a job, for the HTTP layer to turn into a status code.
enum class JobFate { kDone, kExpired, kAbandoned };

// True once nobody waits for the job's result any more (its client closed the connection).
using ClientGone = std::function<bool()>;

template <typename T>
struct JobOutcome {
  JobFate fate = JobFate::kDone;
  Result<T> result = Status::Error("not run");
  double queue_seconds = 0, compute_seconds = 0;
};

// Called after each batch: its size in windows and requests, and how long it computed.
using BatchObserver = std::function<void(int windows, int requests, double compute_seconds)>;

class Batcher {
 public:
  Batcher(std::shared_ptr<const Stylizer> stylizer, const BatcherOptions& options, BatchObserver observer = {});
  ~Batcher();  // Finishes what is queued, then joins the workers.

  // Each returns no future when the queue is full or the batcher is stopping: answer 503. A job
  // whose deadline has passed, or whose client is gone, when a worker takes it is not computed.
  std::optional<std::future<JobOutcome<StylizedMotion>>> submit(TransferRequest request, Clock::time_point deadline,
                                                                ClientGone gone = {});
  std::optional<std::future<JobOutcome<StylizedMotion>>> submit(ProjectRequest request, Clock::time_point deadline,
                                                                ClientGone gone = {});
  // Work that is not batched with others (interpolation sweeps, contact editing, metrics) but
  // still runs on the workers, so that the HTTP threads never compute. The task must own all
  // it reads and writes (capture by value, results in shared state): it may still be running
  // after its caller has stopped waiting (deadline passed) and gone.
  std::optional<std::future<JobOutcome<bool>>> submit(std::function<void()> task, Clock::time_point deadline,
                                                      ClientGone gone = {});

  // Stops taking jobs; the queued ones still run. Returns when the workers are done.
  void stop();
  int queue_depth() const;
  const BatcherOptions& options() const { return options_; }

 private:
  template <typename Request, typename T>
  struct Pending {
    using Result = T;
    Request request;
    Clock::time_point deadline, queued;
    ClientGone gone;
    int windows;
    // Why it will not run (expired, abandoned), or kDone when it should.
    JobFate fate_at(Clock::time_point now) const {
      if (now > deadline) return JobFate::kExpired;
      return gone && gone() ? JobFate::kAbandoned : JobFate::kDone;
    }
    std::promise<JobOutcome<T>> promise;
  };
  using TransferJob = Pending<TransferRequest, StylizedMotion>;
  using ProjectJob = Pending<ProjectRequest, StylizedMotion>;
  using TaskJob = Pending<std::function<void()>, bool>;
  using Job = std::variant<std::unique_ptr<TransferJob>, std::unique_ptr<ProjectJob>, std::unique_ptr<TaskJob>>;

  bool enqueue(Job job);
  template <typename JobType>
  std::optional<std::future<JobOutcome<typename JobType::Result>>> queue_job(decltype(JobType::request) request,
                                                                           int windows, Clock::time_point deadline,
                                                                           ClientGone gone);
  void work();
  // Takes the next job and, if it batches, more of its kind up to max_batch windows.
  std::vector<Job> take_batch(std::unique_lock<std::mutex>& lock);
  void run_batch(std::vector<Job>& batch);

  std::shared_ptr<const Stylizer> stylizer_;
  BatcherOptions options_;
  BatchObserver observer_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Job> queue_;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace motionstyle::server
