#pragma once
// Streaming writers for parameter tracks (docs/TRACKS.md): the model's parameters at every
// frame, as JSON or CSV, written to a std::ostream one frame at a time. A writer keeps only
// a reusable line buffer, so memory does not grow with the number of frames.
//
// JSON (one document; the header and the sounds first, then one frame per line):
//   {"library": NAME, "fps": F, "duration": SECONDS, "blend": MODE,
//    "muscles": [NAME, ...],
//    "sounds": [{"key", "text", "kind": "letter"|"pause"|"rest", "offset", "length",
//                "start", "end"}, ...],
//    "frames": [{"t", "sound": INDEX INTO sounds,
//                "muscles": {NAME: {"alpha0", "beta0", "r0"}, ...},
//                "landmarks": {"mouth_open", "mouth_width", "protrusion"},
//                "net": [[x, y, z], ...]   (only when the header asks: nu*nv, i + nu*j)
//               }, ...]}
// CSV (RFC 4180; fields quoted only when they hold , " CR or LF):
//   t,sound,key,<m>.alpha0,<m>.beta0,<m>.r0,...(per muscle, library order),
//   mouth_open,mouth_width,protrusion
// Numbers are written with the shortest representation that reads back to the same double
// (std::to_chars). A non-finite number is refused (std::invalid_argument), a failing stream
// raises std::runtime_error ("cannot write the track").
#include <cstddef>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "articula/head/pose_library.hpp"
#include "articula/speech/timeline.hpp"

namespace articula {

enum class TrackFormat { Json, Csv };
std::optional<TrackFormat> parseTrackFormat(std::string_view name);  // "json", "csv"

struct TrackHeader {
    std::string library;  // the library's name
    double fps = 30.0;
    double duration = 0.0;  // seconds
    BlendMode blend = BlendMode::Linear;
    std::vector<std::string> muscles;  // names, in the order frames give amplitudes
    bool net = false;                  // frames carry the deformed net (JSON only)
};

struct TrackFrame {
    double t = 0.0;
    std::size_t sound = 0;                      // index into the sounds written by begin()
    std::string_view key;                       // that sound's key (CSV writes it on each row)
    std::span<const MuscleActivation> muscles;  // one per header muscle, same order
    double mouthOpen = 0.0, mouthWidth = 0.0, protrusion = 0.0;
    std::span<const glm::dvec3> net;  // nu*nv points when header.net, else ignored
};

class TrackWriter {
  public:
    virtual ~TrackWriter() = default;
    // Writes the header (and, in JSON, the sounds). Call once, first. The CSV writer throws
    // std::invalid_argument when header.net is set (CSV has no room for the net).
    virtual void begin(const TrackHeader& header, std::span<const TimedSound> sounds) = 0;
    // Throws std::invalid_argument when frame.muscles does not match the header's muscles.
    virtual void frame(const TrackFrame& frame) = 0;
    // Closes the document and flushes. Call once, last.
    virtual void end() = 0;
};

std::unique_ptr<TrackWriter> makeTrackWriter(TrackFormat format, std::ostream& out);

}  // namespace articula
