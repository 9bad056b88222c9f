#include "server/batcher.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>

#include "server_process.h"

namespace motionstyle::server {
namespace {

using namespace std::chrono_literals;

std::shared_ptr<const Stylizer> stylizer() {
  static const auto kStylizer = [] {
    StylizerOptions options;
    options.max_batch = 16;
    options.overlap = 20;
    return Stylizer::Load(testing::source_path("models/default"), options).value();
  }();
  return kStylizer;
}

Clock::time_point in(std::chrono::milliseconds ms) { return Clock::now() + ms; }

// Keeps the only worker busy until release() is called.
struct Blocker {
  std::promise<void> started, release_signal;
  std::shared_future<void> released = release_signal.get_future().share();
  std::function<void()> task() {
    return [this] {
      started.set_value();
      released.wait();
    };
  }
  void release() { release_signal.set_value(); }
};

TEST(Batcher, AJobOutlivesACallerThatStoppedWaiting) {
  auto written = std::make_shared<std::atomic<int>>(0);
  {
    Batcher batcher(stylizer(), {1, 16, 0, 8});
    {
      // The caller takes the future and drops it at once, as a handler does on 504.
      auto future = batcher.submit(
          [written] {
            std::this_thread::sleep_for(50ms);
            written->store(42);
          },
          in(10ms));
      ASSERT_TRUE(future);
    }
    batcher.stop();
  }
  EXPECT_EQ(written->load(), 42);
}

TEST(Batcher, DropsAJobWhoseDeadlinePassedInTheQueue) {
  Batcher batcher(stylizer(), {1, 16, 0, 8});
  Blocker blocker;
  auto busy = batcher.submit(blocker.task(), in(10s));
  blocker.started.get_future().wait();
  std::atomic<bool> ran{false};
  auto late = batcher.submit([&ran] { ran = true; }, in(20ms));
  ASSERT_TRUE(late);
  std::this_thread::sleep_for(60ms);
  blocker.release();
  EXPECT_EQ(late->get().fate, JobFate::kExpired);
  EXPECT_FALSE(ran);
  EXPECT_EQ(busy->get().fate, JobFate::kDone);
}

TEST(Batcher, DropsAJobWhoseCallerIsGone) {
  Batcher batcher(stylizer(), {1, 16, 0, 8});
  Blocker blocker;
  auto busy = batcher.submit(blocker.task(), in(10s));
  blocker.started.get_future().wait();
  std::atomic<bool> ran{false};
  auto abandoned = batcher.submit([&ran] { ran = true; }, in(10s), [] { return true; });
  blocker.release();
  EXPECT_EQ(abandoned->get().fate, JobFate::kAbandoned);
  EXPECT_FALSE(ran);
}

TEST(Batcher, RefusesWorkBeyondItsQueue) {
  Batcher batcher(stylizer(), {1, 16, 0, 1});
  Blocker blocker;
  auto busy = batcher.submit(blocker.task(), in(10s));
  blocker.started.get_future().wait();
  auto queued = batcher.submit([] {}, in(10s));
  auto refused = batcher.submit([] {}, in(10s));
  EXPECT_TRUE(queued);
  EXPECT_FALSE(refused);
  blocker.release();
  EXPECT_EQ(queued->get().fate, JobFate::kDone);
}

TEST(Batcher, DrainRunsWhatIsQueuedAndRefusesWhatComesAfter) {
  Batcher batcher(stylizer(), {1, 16, 0, 8});
  Blocker blocker;
  auto busy = batcher.submit(blocker.task(), in(10s));
  blocker.started.get_future().wait();
  std::atomic<int> ran{0};
  auto a = batcher.submit([&ran] { ++ran; }, in(10s));
  auto b = batcher.submit([&ran] { ++ran; }, in(10s));
  std::thread stopper([&] { batcher.stop(); });
  std::this_thread::sleep_for(20ms);
  EXPECT_FALSE(batcher.submit([] {}, in(10s)));
  blocker.release();
  stopper.join();
  EXPECT_EQ(ran.load(), 2);
  EXPECT_EQ(a->get().fate, JobFate::kDone);
}

TEST(Batcher, ATransferJobOwnsItsRequest) {
  auto clip = parse_bvh(testing::read_text(testing::sample_path("dataset-2_walk_normal_001"))).value();
  Batcher batcher(stylizer(), {1, 16, 0, 8});
  std::optional<std::future<JobOutcome<StylizedMotion>>> future;
  {
    TransferRequest request{{clip, {}}, {std::nullopt, "elderly"}, std::nullopt, std::nullopt, {}, 1.0};
    future = batcher.submit(std::move(request), in(60s));
  }  // The request is gone from here; the job must not need it.
  ASSERT_TRUE(future);
  const JobOutcome<StylizedMotion> outcome = future->get();
  ASSERT_TRUE(outcome.result.ok()) << outcome.result.message();
  EXPECT_EQ(outcome.result.value().clip.frames, clip.frames);
}

}  // namespace
}  // namespace motionstyle::server
