#pragma once
/// @file
/// Reading a small input file (a scenario) safely: only a regular file is read, never a FIFO
/// (which would block), a device (/dev/zero would never end) or a folder, and never more than a
/// size cap, so that reading is bounded in time and memory.

#include <cstddef>
#include <string>

namespace dynlift {

/// The largest scenario file read [bytes]: the default scenario is ~5 KiB.
constexpr std::size_t kMaxScenarioBytes = std::size_t(1) << 20;

/// The text of the regular file at `path`, at most `max_bytes` long.
/// Opened with O_RDONLY | O_NONBLOCK | O_CLOEXEC and checked with fstat before any read.
/// @param path the file to read.
/// @param max_bytes the largest size accepted [bytes], e.g. kMaxScenarioBytes; at most one byte
///        more is read, so a larger file is refused without reading it whole.
/// @param what how the message names the file, e.g. "scenario file".
/// @return the file's whole content.
/// @throws InputError, one line naming the path and the rule: missing or unreadable, a folder,
///         not a regular file (FIFO, device, socket), larger than `max_bytes`.
std::string readTextFile(const std::string& path, std::size_t max_bytes, const std::string& what);

}  // namespace dynlift
