// stream_recording() with the parsing on a second thread: the caller's thread gets the chunks
// (and runs the tracker and the writers on them) while the next ones are parsed. On two cores
// this overlaps the reading of a long file with the rest of `footnav track`.
#pragma once

#include <string>

#include "footnav/io/read_recording.hpp"

namespace footnav::io {

/// As stream_recording(); `on_start` and `on_samples` are called on the calling thread, in
/// order. At most a few chunks wait between the two threads (bounded memory).
Result<Recording> stream_recording_read_ahead(const std::string& path, const ReadOptions& options,
                                              const SampleChunkFn& on_samples,
                                              const RecordingStartFn& on_start = {});

}  // namespace footnav::io
