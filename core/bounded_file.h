#pragma once

// Bounded, checked reading of the files every process loads (URDFs, meshes, scenarios, logs,
// key files): opened without blocking, regular files only, the size checked against a
// documented maximum before anything is allocated or cast (docs/security.md).
// Not installed with the core (a helper of its sources and of the layers above).

#include <cstdint>
#include <string>

namespace augtask {

/// The documented maxima (bytes), one per kind of file.
inline constexpr std::uint64_t kMaxUrdfBytes = std::uint64_t{8} << 20;       // 8 MiB
inline constexpr std::uint64_t kMaxMeshBytes = std::uint64_t{256} << 20;     // 256 MiB
inline constexpr std::uint64_t kMaxScenarioBytes = std::uint64_t{1} << 20;   // 1 MiB
inline constexpr std::uint64_t kMaxLogBytes = std::uint64_t{256} << 30;      // 256 GiB
inline constexpr std::uint64_t kMaxCsvBytes = std::uint64_t{4} << 30;        // 4 GiB
inline constexpr std::uint64_t kMaxKeyFileBytes = 4096;

/// Opens `path` read-only with O_NONBLOCK | O_CLOEXEC (a FIFO does not block), fstat()s it and
/// refuses anything that is not a regular file (a FIFO, a device such as /dev/zero, a folder,
/// a socket) and a size above `max_bytes`. Returns the open descriptor (the caller closes it)
/// and its size in `*size` if given.
/// @throws std::runtime_error "PATH: PROBLEM", e.g. "m.stl: 4294967296 bytes, above the limit
///         of 268435456 bytes (256 MiB) for this kind of file (mesh)", "k: is a FIFO (named
///         pipe), not a regular file (auth key)", "x: no such file (URDF)".
int OpenBoundedFile(const std::string& path, std::uint64_t max_bytes, const std::string& what,
                    std::uint64_t* size = nullptr);

/// The whole file, opened and checked by OpenBoundedFile; also an error if it grows past
/// `max_bytes` while being read.
std::string ReadBoundedFile(const std::string& path, std::uint64_t max_bytes,
                            const std::string& what);

/// "268435456 bytes (256 MiB)": a limit as the messages and docs print it.
std::string DescribeBytes(std::uint64_t bytes);

}  // namespace augtask
