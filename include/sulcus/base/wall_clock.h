#ifndef sulcus_base_wall_clock_h
#define sulcus_base_wall_clock_h

#include <chrono>

namespace sulcus
{
  /** The clock of the per-phase timings that --timings reports. */
  using Clock = std::chrono::steady_clock;

  /** Wall time in seconds since @p start. */
  inline double
  seconds_since(const Clock::time_point start)
  {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }
} // namespace sulcus

#endif
