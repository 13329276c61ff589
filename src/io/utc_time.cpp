#include "footnav/io/utc_time.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

namespace footnav::io {

std::string utc_time_text(double utc_s) {
  // Whole milliseconds first, so that 59.9996 s does not print as 59.1000 or 60.000.
  const double ms_total = std::floor(utc_s * 1000 + 0.5);
  const std::time_t secs = std::time_t(std::floor(ms_total / 1000));
  const int ms = int(ms_total - double(secs) * 1000);
  std::tm tm{};
  ::gmtime_r(&secs, &tm);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1,
                tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
  return buf;
}

bool parse_utc_time(std::string_view text, double* utc_s) {
  const std::string s(text);
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, used = 0;
  double second = 0;
  if (std::sscanf(s.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf%n", &year, &month, &day, &hour, &minute, &second,
                  &used) != 6)
    return false;
  if (size_t(used) + 1 != s.size() || (s.back() != 'Z' && s.back() != 'z')) return false;
  if (month < 1 || month > 12 || day < 1 || day > 31 || hour < 0 || hour > 23 || minute < 0 || minute > 59 || !(second >= 0) ||
      second >= 61 || year < 1970)
    return false;
  std::tm tm{};
  tm.tm_year = year - 1900;
  tm.tm_mon = month - 1;
  tm.tm_mday = day;
  tm.tm_hour = hour;
  tm.tm_min = minute;
  const std::time_t t = ::timegm(&tm);
  if (tm.tm_mday != day) return false;  // 31 April and the like roll over
  *utc_s = double(t) + second;
  return true;
}

}  // namespace footnav::io
