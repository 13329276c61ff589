// Manifest evaluation: read each recording (footnav::io), track it (footnav::pipeline) and
// compute the metrics of its truth entries (evaluate_truths). Recordings run in parallel on
// std::threads; each result lands in its manifest slot, so the output does not depend on the
// number of jobs. A recording that fails to read or track gets its error and the run goes on.
#pragma once

#include <functional>
#include <string>

#include <vector>

#include "footnav/eval/manifest.hpp"
#include "footnav/pipeline/track.hpp"
#include "footnav/pipeline/track_pair.hpp"
#include "footnav/eval/results.hpp"

namespace footnav::eval {

/// Evaluates one recording: read, track with `method`, metrics (plus samples, duration_s, steps).
RecordingResult evaluate_recording(const RecordingEntry& recording, const std::string& method);
/// The same with every tracking option given (options.method included).
RecordingResult evaluate_recording(const RecordingEntry& recording, const pipeline::TrackOptions& options);

/// Tracked with its partner (the other foot of the same walk, core/pair): its metrics are its
/// foot's in the fused solution. A recording without a partner is evaluated alone.
RecordingResult evaluate_recording_paired(const Manifest& manifest, const RecordingEntry& recording,
                                          const pipeline::PairOptions& options);

/// The result of a recording already tracked: its metrics against the truth and the faults.
RecordingResult result_of_tracked(const RecordingEntry& recording, const std::vector<core::ImuSample>& samples,
                                  const pipeline::TrackResult& tracked);

/// Runs `evaluate` on every recording with up to `jobs` threads (0: hardware concurrency).
/// `evaluate` must be safe to call from several threads at once.
ManifestResults run_manifest_with(const Manifest& manifest, const std::string& method,
                                  unsigned jobs,
                                  const std::function<RecordingResult(const RecordingEntry&)>& evaluate);

/// run_manifest_with(manifest, method, jobs, evaluate_recording with method).
ManifestResults run_manifest(const Manifest& manifest, const std::string& method, unsigned jobs);

}  // namespace footnav::eval
