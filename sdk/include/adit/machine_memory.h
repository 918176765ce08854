// The machine's free memory and sizes in words, for the estimates that
// refuse work before it is allocated (the BEM solver's matrix, the host's
// grids): one reading of /proc/meminfo for the host and every plugin.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <string>

namespace adit {

// MemAvailable of /proc/meminfo in bytes; 0 when it cannot be read.
inline std::size_t available_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key, unit;
  std::size_t kilobytes = 0;
  while (meminfo >> key >> kilobytes >> unit)
    if (key == "MemAvailable:") return kilobytes * 1024;
  return 0;
}

// "1.7 GB", "350 MB" (at least "1 MB").
inline std::string format_bytes(double bytes) {
  char text[32];
  if (bytes >= 1e9)
    std::snprintf(text, sizeof text, "%.1f GB", bytes / 1e9);
  else
    std::snprintf(text, sizeof text, "%.0f MB", std::max(1.0, bytes / 1e6));
  return text;
}

}  // namespace adit
