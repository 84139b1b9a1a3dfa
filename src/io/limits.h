// tvplan io — the limits every input is held to (schemas/FORMAT.md, "Limits").
//
// Each bounds the work or memory an input can ask for, so that any file is read, checked and
// refused or planned in bounded time and memory. Beyond a limit the reader stops with
// `file:line: message` naming the limit (exit 2). They are compile-time constants; a scene that
// needs more is better split or coarsened than the limit raised.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tvplan::limits {

// Files: anything else (folders, FIFOs, devices, sockets) is refused before it is opened.
constexpr std::uint64_t kSceneFileBytes = 64ull << 20;   ///< scene XML [bytes] (64 MiB)
constexpr std::uint64_t kMeshFileBytes = 256ull << 20;   ///< one mesh file [bytes] (256 MiB)
constexpr std::uint64_t kCsvFileBytes = 256ull << 20;    ///< a trajectory or base-point CSV [bytes]

// Robots: parsing and the topology are at most quadratic in these.
constexpr int kLinksPerRobot = 10000;
constexpr int kJointsPerRobot = 10000;
constexpr int kObstacles = 10000;                ///< per scene
constexpr std::size_t kNameCharacters = 100;     ///< of a robot, link, joint, obstacle or task name

// Geometry.
constexpr int kMaxSegments = 256;                ///< facets around a tessellated circle
constexpr std::int64_t kSceneTriangles = 1000000;  ///< triangles of all shapes of a scene
constexpr double kMaxLength = 1e6;               ///< any coordinate, size or radius [m]

// Planning parameters.
constexpr double kMinPrecision = 1e-6;           ///< p [m]
constexpr double kPrecisionPerExtent = 1e-9;     ///< p ≥ this × the scene's extent
constexpr double kMaxTime = 1e5;                 ///< |t| of task times, keyframes and periods [s]
constexpr double kMinTimeDistance = 1e-6;        ///< δ and the time step size [s]
constexpr int kMaxRandomSet = 100000;            ///< random_set (trajectories held at once)
constexpr int kMaxRandom = 1000000;              ///< max_random (random moves)

// Values in CSV files.
constexpr double kMaxCsvValue = 1e12;            ///< |v| of any cell [SI]
constexpr double kMinCsvTimeStep = 1e-9;         ///< between consecutive rows [s]

// Messages.
constexpr std::size_t kEchoedCharacters = 60;    ///< of a value repeated in a message

}  // namespace tvplan::limits
