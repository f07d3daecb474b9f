// The x-IMU3 decoder on arbitrary bytes: never crashes, every frame is counted
// once, and the result is independent of how the bytes are chunked.
#include "fuzz_check.hpp"
#include "nav/io/ximu3.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace {

namespace x = footnav::io::ximu3;

struct Run {
  std::vector<footnav::ImuSample> samples;
  x::Counters c;
  std::size_t responses = 0;
};

Run decode(const std::uint8_t* data, std::size_t size, bool chunked) {
  x::Decoder dec;
  Run r;
  std::size_t pos = 0;
  std::size_t i = 0;
  while (pos < size) {
    const std::size_t n =
        chunked ? std::min<std::size_t>(size - pos, data[i++ % size] % 37 + 1) : size - pos;
    dec.feed({data + pos, n}, r.samples);
    r.responses += dec.takeResponses().size();
    pos += n;
  }
  dec.finish(r.samples);
  r.c = dec.counters();
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Run a = decode(data, size, false);
  const Run b = decode(data, size, true);
  FUZZ_CHECK(a.c.bytes == size && b.c.bytes == size);
  FUZZ_CHECK(a.c.frames == b.c.frames && a.c.inertial == b.c.inertial);
  FUZZ_CHECK(a.c.damagedFrames() == b.c.damagedFrames() && a.c.badFrameBytes == b.c.badFrameBytes);
  FUZZ_CHECK(a.c.frames ==
             a.c.inertial + a.c.magnetometer + a.c.otherKnown + a.c.commands + a.c.damagedFrames());
  FUZZ_CHECK(a.c.commands == a.responses && b.responses == a.responses);
  FUZZ_CHECK(a.c.lostSamples == b.c.lostSamples && a.c.clippedSamples == b.c.clippedSamples);
  FUZZ_CHECK(a.samples.size() == b.samples.size() && a.samples.size() == a.c.samples);
  FUZZ_CHECK(a.c.samples + a.c.rejectedSamples + a.c.duplicateSamples == a.c.inertial);
  double last = -1.0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const footnav::ImuSample& s = a.samples[i];
    FUZZ_CHECK(s.t == b.samples[i].t && s.t > last);
    FUZZ_CHECK(s.acc.allFinite() && s.gyr.allFinite());
    FUZZ_CHECK(s.hasMag() == b.samples[i].hasMag());
    last = s.t;
  }
  return 0;
}
