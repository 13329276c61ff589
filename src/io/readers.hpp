// Internal: one reader per format, dispatched by read_recording().
#pragma once

#include <string>

#include "footnav/io/read_recording.hpp"

namespace footnav::io::detail {

Result<Recording> read_xio_ngimu_csv(const std::string& path, const SampleStream* stream = nullptr);
Result<Recording> read_ximu_csv(const std::string& path, const SampleStream* stream = nullptr);
Result<Recording> read_pyshoe_mat(const std::string& path, const SampleStream* stream = nullptr);
Result<Recording> read_microstrain_csv(const std::string& path, const SampleStream* stream = nullptr);
Result<Recording> read_openshoe_txt(const std::string& path, const SampleStream* stream = nullptr);
Result<Recording> read_gaitmap_csv(const std::string& path, const std::string& sensor, const SampleStream* stream = nullptr);
Result<Recording> read_xsens_txt(const std::string& path, const SampleStream* stream = nullptr);
Result<Recording> read_generic_csv(const std::string& path, const ReadOptions& options, const SampleStream* stream = nullptr);

}  // namespace footnav::io::detail
