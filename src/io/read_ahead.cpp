#include "footnav/io/read_ahead.hpp"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace footnav::io {

namespace {

/// Chunks between the parsing thread and the caller: a fixed pool of buffers, so the parser
/// waits when the caller is behind.
class ChunkQueue {
 public:
  static constexpr size_t kBuffers = 8;

  ChunkQueue() {
    for (size_t i = 0; i < kBuffers; ++i) free_.emplace_back();
  }

  /// Parser side: copies a chunk in, waiting for a free buffer.
  void put(const core::ImuSample* s, size_t n) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return !free_.empty(); });
    std::vector<core::ImuSample> buffer = std::move(free_.back());
    free_.pop_back();
    lock.unlock();
    buffer.assign(s, s + n);
    lock.lock();
    full_.push_back(std::move(buffer));
    changed_.notify_all();
  }

  void close(Result<Recording> result) {
    std::lock_guard<std::mutex> lock(mutex_);
    result_.emplace(std::move(result));
    changed_.notify_all();
  }

  /// Caller side: the next chunk, or false once the parser is done and nothing is left.
  bool take(std::vector<core::ImuSample>* out) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return !full_.empty() || result_.has_value(); });
    if (full_.empty()) return false;
    *out = std::move(full_.front());
    full_.pop_front();
    return true;
  }

  /// Caller side: hands a buffer back to the pool.
  void give_back(std::vector<core::ImuSample>&& buffer) {
    std::lock_guard<std::mutex> lock(mutex_);
    buffer.clear();
    free_.push_back(std::move(buffer));
    changed_.notify_all();
  }

  /// Parser side, before its first put().
  void start(const Recording& r) {
    std::lock_guard<std::mutex> lock(mutex_);
    start_.emplace(r);
  }
  /// Caller side: the start, once (after the first take() it is there if the parser gave one).
  std::optional<Recording> take_start() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<Recording> r = std::move(start_);
    start_.reset();
    return r;
  }

  Result<Recording> result() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::move(*result_);
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::vector<core::ImuSample>> free_;
  std::deque<std::vector<core::ImuSample>> full_;
  std::optional<Result<Recording>> result_;
  std::optional<Recording> start_;
};

}  // namespace

Result<Recording> stream_recording_read_ahead(const std::string& path, const ReadOptions& options,
                                              const SampleChunkFn& on_samples,
                                              const RecordingStartFn& on_start) {
  ChunkQueue queue;
  std::thread parser([&] {
    queue.close(stream_recording(
        path, options, [&queue](const core::ImuSample* s, size_t n) { queue.put(s, n); },
        [&queue](const Recording& r) { queue.start(r); }));
  });
  std::vector<core::ImuSample> chunk;
  while (queue.take(&chunk)) {
    if (std::optional<Recording> start = queue.take_start(); start && on_start) on_start(*start);
    on_samples(chunk.data(), chunk.size());
    queue.give_back(std::move(chunk));
  }
  parser.join();
  return queue.result();
}

}  // namespace footnav::io
