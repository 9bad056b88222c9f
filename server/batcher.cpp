#include "server/batcher.h"

#include <algorithm>
#include <cmath>

#include "core/motion/resample.h"

namespace motionstyle::server {
namespace {

int model_frames(const Clip& clip) {
  return static_cast<int>(std::floor(clip.frames * clip.frame_time / kModelFrameTime + 1e-6));
}

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

Batcher::Batcher(std::shared_ptr<const Stylizer> stylizer, const BatcherOptions& options, BatchObserver observer)
    : stylizer_(std::move(stylizer)), options_(options), observer_(std::move(observer)) {
  options_.workers = std::max(1, options_.workers);
  options_.max_batch = std::max(1, options_.max_batch);
  options_.max_queue = std::max(1, options_.max_queue);
  for (int i = 0; i < options_.workers; ++i) workers_.emplace_back([this] { work(); });
}

Batcher::~Batcher() { stop(); }

void Batcher::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  ready_.notify_all();
  for (std::thread& t : workers_) {
    if (t.joinable()) t.join();
  }
}

int Batcher::queue_depth() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(queue_.size());
}

bool Batcher::enqueue(Job job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_ || static_cast<int>(queue_.size()) >= options_.max_queue) return false;
    queue_.push_back(std::move(job));
  }
  ready_.notify_one();
  return true;
}

template <typename JobType>
std::optional<std::future<JobOutcome<typename JobType::Result>>> Batcher::queue_job(
    decltype(JobType::request) request, int windows, Clock::time_point deadline, ClientGone gone) {
  auto job = std::make_unique<JobType>();
  job->request = std::move(request);
  job->windows = windows;
  job->deadline = deadline;
  job->gone = std::move(gone);
  job->queued = Clock::now();
  auto future = job->promise.get_future();
  if (!enqueue(std::move(job))) return std::nullopt;
  return future;
}

std::optional<std::future<JobOutcome<StylizedMotion>>> Batcher::submit(TransferRequest request,
                                                                     Clock::time_point deadline, ClientGone gone) {
  const int windows = stylizer_->windows_for(model_frames(request.content.clip));
  return queue_job<TransferJob>(std::move(request), windows, deadline, std::move(gone));
}

std::optional<std::future<JobOutcome<StylizedMotion>>> Batcher::submit(ProjectRequest request,
                                                                     Clock::time_point deadline, ClientGone gone) {
  const int windows = stylizer_->windows_for(model_frames(request.motion.clip));
  return queue_job<ProjectJob>(std::move(request), windows, deadline, std::move(gone));
}

std::optional<std::future<JobOutcome<bool>>> Batcher::submit(std::function<void()> task, Clock::time_point deadline,
                                                            ClientGone gone) {
  return queue_job<TaskJob>(std::move(task), 0, deadline, std::move(gone));
}

std::vector<Batcher::Job> Batcher::take_batch(std::unique_lock<std::mutex>& lock) {
  std::vector<Job> batch;
  ready_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
  if (queue_.empty()) return batch;
  batch.push_back(std::move(queue_.front()));
  queue_.pop_front();
  const size_t kind = batch[0].index();
  if (kind == 2) return batch;  // Tasks run alone.
  const auto windows_of = [](const Job& j) {
    return std::visit([](const auto& p) { return p->windows; }, j);
  };
  int windows = windows_of(batch[0]);
  // On a CPU a bigger batch is only a little cheaper per window, so a batch never takes more
  // than its share of the waiting work: the other workers get theirs and run in parallel.
  int waiting = windows;
  for (const Job& j : queue_) waiting += j.index() == kind ? windows_of(j) : 0;
  const int limit = std::clamp((waiting + options_.workers - 1) / options_.workers, 1, options_.max_batch);
  const Clock::time_point until = Clock::now() + std::chrono::milliseconds(options_.max_delay_ms);
  while (windows < limit) {
    // Same-kind jobs that fit, in arrival order.
    for (auto it = queue_.begin(); it != queue_.end() && windows < limit;) {
      if (it->index() == kind && windows + windows_of(*it) <= limit) {
        windows += windows_of(*it);
        batch.push_back(std::move(*it));
        it = queue_.erase(it);
      } else {
        ++it;
      }
    }
    // A lone request does not wait: at low load the delay would only add latency. Once requests
    // arrive together, a few milliseconds more fill the batch.
    if (batch.size() == 1 || windows >= limit || stopping_ || Clock::now() >= until) break;
    ready_.wait_until(lock, until);
  }
  return batch;
}

void Batcher::work() {
  for (;;) {
    std::vector<Job> batch;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      batch = take_batch(lock);
      if (batch.empty()) return;  // Stopping and nothing left.
    }
    // Another worker may now gather what arrived meanwhile.
    ready_.notify_one();
    run_batch(batch);
  }
}

namespace {

// Runs `engine` on the requests of the jobs that are still wanted and fulfils every promise.
template <typename JobPtr, typename Engine>
void run_jobs(std::vector<JobPtr*>& jobs, Engine engine, const BatchObserver& observer) {
  const Clock::time_point start = Clock::now();
  using Request = decltype(jobs[0]->get()->request);
  std::vector<Request> requests;
  std::vector<JobPtr*> live;
  for (JobPtr* j : jobs) {
    if (const JobFate fate = (*j)->fate_at(start); fate != JobFate::kDone) {
      JobOutcome<StylizedMotion> dropped;
      dropped.fate = fate;
      dropped.queue_seconds = std::chrono::duration<double>(start - (*j)->queued).count();
      (*j)->promise.set_value(std::move(dropped));
    } else {
      requests.push_back(std::move((*j)->request));
      live.push_back(j);
    }
  }
  if (live.empty()) return;
  std::vector<Result<StylizedMotion>> results;
  try {
    results = engine(requests);
  } catch (const std::exception& e) {
    results.assign(live.size(), Status::Error(std::string("internal error: ") + e.what()));
  }
  const Clock::time_point end = Clock::now();
  int windows = 0;
  for (size_t i = 0; i < live.size(); ++i) {
    JobOutcome<StylizedMotion> outcome;
    outcome.result = std::move(results[i]);
    outcome.queue_seconds = std::chrono::duration<double>(start - (*live[i])->queued).count();
    outcome.compute_seconds = std::chrono::duration<double>(end - start).count();
    windows += (*live[i])->windows;
    (*live[i])->promise.set_value(std::move(outcome));
  }
  if (observer) observer(windows, static_cast<int>(live.size()), std::chrono::duration<double>(end - start).count());
}

}  // namespace

void Batcher::run_batch(std::vector<Job>& batch) {
  if (batch[0].index() == 2) {
    auto& job = std::get<2>(batch[0]);
    const Clock::time_point start = Clock::now();
    JobOutcome<bool> outcome;
    outcome.queue_seconds = seconds_between(job->queued, start);
    outcome.fate = job->fate_at(start);
    if (outcome.fate == JobFate::kDone) {
      try {
        job->request();
        outcome.result = true;
      } catch (const std::exception& e) {
        outcome.result = Status::Error(std::string("internal error: ") + e.what());
      }
      outcome.compute_seconds = seconds_between(start, Clock::now());
    }
    job->promise.set_value(std::move(outcome));
    return;
  }
  if (batch[0].index() == 0) {
    std::vector<std::unique_ptr<TransferJob>*> jobs;
    for (Job& j : batch) jobs.push_back(&std::get<0>(j));
    run_jobs(jobs, [&](const std::vector<TransferRequest>& r) { return stylizer_->transfer(r); }, observer_);
  } else {
    std::vector<std::unique_ptr<ProjectJob>*> jobs;
    for (Job& j : batch) jobs.push_back(&std::get<1>(j));
    run_jobs(jobs, [&](const std::vector<ProjectRequest>& r) { return stylizer_->project(r); }, observer_);
  }
}

}  // namespace motionstyle::server
