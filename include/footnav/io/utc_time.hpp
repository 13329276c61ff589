// UTC times as text (ISO 8601 / RFC 3339, the "Z" form), for the map files' timestamps.
#pragma once

#include <string>
#include <string_view>

namespace footnav::io {

/// "2026-05-01T09:30:00.250Z" for s since 1970-01-01T00:00:00Z, to the millisecond.
std::string utc_time_text(double utc_s);

/// "YYYY-MM-DDTHH:MM:SS[.fff]Z" to s since 1970-01-01T00:00:00Z; false when not that form.
bool parse_utc_time(std::string_view text, double* utc_s);

}  // namespace footnav::io
