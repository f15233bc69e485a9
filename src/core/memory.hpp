#pragma once
// Process memory figures for statistics.
#include <cstddef>

namespace asymov {

// Peak resident set size of this process in bytes (VmHWM), or 0 where it cannot be read.
std::size_t peakResidentBytes();

}  // namespace asymov
