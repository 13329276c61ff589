#include "footnav/eval/run_manifest.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <system_error>
#include <thread>
#include <vector>

#include "footnav/eval/detected_gait_events.hpp"
#include "footnav/eval/evaluate.hpp"
#include "footnav/eval/truth_files.hpp"
#include "footnav/io/read_recording.hpp"
#include "footnav/pipeline/track.hpp"

namespace footnav::eval {

RecordingResult evaluate_recording(const RecordingEntry& recording, const std::string& method) {
  pipeline::TrackOptions options;
  options.method = method;
  return evaluate_recording(recording, options);
}

RecordingResult evaluate_recording(const RecordingEntry& recording, const pipeline::TrackOptions& options) {
  RecordingResult out;
  out.id = recording.id;
  io::ReadOptions read;
  read.format = recording.format;
  read.sensor = recording.sensor;
  io::Result<io::Recording> rec = io::read_recording(recording.path.string(), read);
  if (!rec) {
    out.error = rec.error().to_string();
    return out;
  }
  const std::vector<core::ImuSample>& samples = rec.value().samples;
  if (samples.empty()) {
    out.error = recording.path.string() + ": no samples";
    return out;
  }
  pipeline::TrackOptions stated = options;
  pipeline::take_stated_gyro_range(rec.value().gyro_range_rad_s, &stated);
  if (options.stance != pipeline::StanceSource::kLabels) {
    return result_of_tracked(recording, samples, pipeline::track(samples, stated));
  }
  // The ceiling of any detector: the trial's stored stance through the same filter.
  if (recording.format != "pyshoe-mat") {
    out.error = recording.path.string() + ": stance=labels: format " + recording.format +
                " stores no stance labels (pyshoe's Vicon trials, pyshoe-mat, do)";
    return out;
  }
  Result<std::vector<uint8_t>> labels = read_pyshoe_stance_labels(recording.path);
  if (!labels) {
    out.error = "stance=labels: " + labels.error;
    return out;
  }
  if (labels.value.size() != samples.size()) {
    out.error = recording.path.string() + ": stance=labels: " + std::to_string(labels.value.size()) +
                " labels for " + std::to_string(samples.size()) + " samples, expected one per sample";
    return out;
  }
  pipeline::TrackOptions with_labels = stated;
  with_labels.stance_labels = std::make_shared<const std::vector<uint8_t>>(std::move(labels.value));
  return result_of_tracked(recording, samples, pipeline::track(samples, with_labels));
}

namespace {

io::Result<io::Recording> read_entry(const RecordingEntry& recording) {
  io::ReadOptions read;
  read.format = recording.format;
  read.sensor = recording.sensor;
  return io::read_recording(recording.path.string(), read);
}

}  // namespace

RecordingResult evaluate_recording_paired(const Manifest& manifest, const RecordingEntry& recording,
                                          const pipeline::PairOptions& options) {
  const RecordingEntry* partner = recording.partner.empty() ? nullptr : find_recording(manifest, recording.partner);
  if (partner == nullptr) return evaluate_recording(recording, options.track);
  RecordingResult out;
  out.id = recording.id;
  io::Result<io::Recording> self = read_entry(recording);
  io::Result<io::Recording> other = read_entry(*partner);
  for (const auto* r : {&self, &other}) {
    if (!*r) {
      out.error = r->error().to_string();
      return out;
    }
    if (r->value().samples.empty()) {
      out.error = (r == &self ? recording : *partner).path.string() + ": no samples";
      return out;
    }
  }
  const bool left = recording.foot == "left";
  const std::vector<core::ImuSample>& l = left ? self.value().samples : other.value().samples;
  const std::vector<core::ImuSample>& r = left ? other.value().samples : self.value().samples;
  pipeline::PairOptions paired = options;
  paired.estimate_clock = !pipeline::same_recording(recording.path.string(), partner->path.string());
  paired.left_gyro_range_rad_s = (left ? self : other).value().gyro_range_rad_s;
  paired.right_gyro_range_rad_s = (left ? other : self).value().gyro_range_rad_s;
  pipeline::PairResult pair = pipeline::track_pair(l, r, paired);
  if (!pair.error.empty()) {
    out.error = pair.error;
    return out;
  }
  return result_of_tracked(recording, self.value().samples, left ? pair.left : pair.right);
}

RecordingResult result_of_tracked(const RecordingEntry& recording, const std::vector<core::ImuSample>& samples,
                                  const pipeline::TrackResult& tracked) {
  RecordingResult out;
  out.id = recording.id;
  if (!tracked.error.empty()) {
    out.error = tracked.error;
    return out;
  }
  out.faults = tracked.summary.faults;
  Result<MetricList> metrics = evaluate_truths(recording, tracked.poses, tracked.steps, &out.warnings);
  if (!metrics) {
    out.error = metrics.error;
    return out;
  }
  out.metrics = {{"samples", double(samples.size())},
                 {"duration_s", samples.back().t_s - samples.front().t_s},
                 {"steps", double(tracked.steps.size())}};
  out.metrics.insert(out.metrics.end(), metrics.value.begin(), metrics.value.end());
  if (!recording.gait_events.source.empty()) {
    Result<GaitEventTimes> truth = read_gait_event_truth(
        recording.gait_events, median_period_s(samples, [](const core::ImuSample& x) { return x.t_s; }));
    if (!truth) {
      // An annotation that cannot be read costs the gait event metrics, not the recording's others.
      if (std::find(out.warnings.begin(), out.warnings.end(), truth.error) == out.warnings.end())
        out.warnings.push_back(truth.error);
    } else {
      const MetricList events = to_metric_list(
          gait_event_metrics(event_times(detect_gait_strides(samples, tracked.poses)), truth.value));
      out.metrics.insert(out.metrics.end(), events.begin(), events.end());
    }
  }
  return out;
}

ManifestResults run_manifest_with(
    const Manifest& manifest, const std::string& method, unsigned jobs,
    const std::function<RecordingResult(const RecordingEntry&)>& evaluate) {
  ManifestResults results;
  results.method = method;
  const std::size_t n = manifest.recordings.size();
  results.recordings.resize(n);
  if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads = std::min<std::size_t>(jobs, n);

  // Largest files first (their cost is about their size), so that no long recording starts
  // last while the other threads idle. Each worker takes the next one and writes only its
  // slot: the results do not depend on the order or the number of threads.
  std::vector<std::size_t> order(n);
  std::vector<std::uintmax_t> size(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    order[i] = i;
    std::error_code ec;
    size[i] = std::filesystem::file_size(manifest.recordings[i].path, ec);
    if (ec) size[i] = 0;
  }
  std::stable_sort(order.begin(), order.end(), [&size](std::size_t a, std::size_t b) { return size[a] > size[b]; });
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k = next++; k < n; k = next++) {
      const std::size_t i = order[k];
      const RecordingEntry& entry = manifest.recordings[i];
      try {
        results.recordings[i] = evaluate(entry);
      } catch (const std::exception& e) {  // e.g. out of memory: this recording fails, not the run
        results.recordings[i] = RecordingResult{entry.id, {}, std::string("failed: ") + e.what(), {}, {}};
      }
      if (results.recordings[i].id.empty()) results.recordings[i].id = entry.id;
    }
  };
  if (threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(threads);
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  return results;
}

ManifestResults run_manifest(const Manifest& manifest, const std::string& method, unsigned jobs) {
  return run_manifest_with(manifest, method, jobs, [&method](const RecordingEntry& r) {
    return evaluate_recording(r, method);
  });
}

}  // namespace footnav::eval
