// How much memory a solve may use, and sizes in words for messages.
#pragma once

#include <cstddef>
#include <string>

namespace adit::bem {

// MemAvailable of /proc/meminfo; 0 when it cannot be read.
std::size_t available_memory_bytes();

// "1.7 GB", "350 MB".
std::string format_bytes(double bytes);

}  // namespace adit::bem
