// StreamDecoder on arbitrary bytes (serial-protocol.md): never crashes, and
// gives identical samples and counters whether the bytes come all at once or
// in chunks whose sizes are taken from the input itself.
#include "fuzz_check.hpp"
#include "nav/io/stream_decoder.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace {

using footnav::ImuSample;
using footnav::io::DecoderCounters;
using footnav::io::Encoding;
using footnav::io::StreamDecoder;

struct Run {
  std::vector<ImuSample> samples;
  DecoderCounters c;
  Encoding encoding = Encoding::Auto;
};

Run decode(const std::uint8_t* data, std::size_t size, Encoding forced, bool chunked) {
  StreamDecoder dec(forced);
  Run r;
  std::size_t pos = 0;
  std::size_t i = 0;
  while (pos < size) {
    const std::size_t n =
        chunked ? std::min<std::size_t>(size - pos, data[i++ % size] % 23 + 1) : size - pos;
    dec.feed({data + pos, n}, r.samples);
    pos += n;
  }
  dec.finish(r.samples);
  r.c = dec.counters();
  r.encoding = dec.encoding();
  return r;
}

void checkSamples(const Run& r) {
  FUZZ_CHECK(r.samples.size() == r.c.samples);
  double last = -1.0;
  for (const auto& s : r.samples) {
    FUZZ_CHECK(std::isfinite(s.t) && s.t > last);
    FUZZ_CHECK(s.acc.allFinite() && s.gyr.allFinite());
    FUZZ_CHECK(s.acc.cwiseAbs().maxCoeff() <= 2000.0 && s.gyr.cwiseAbs().maxCoeff() <= 100.0);
    last = s.t;
  }
}

void checkSame(const Run& a, const Run& b) {
  FUZZ_CHECK(a.samples.size() == b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    FUZZ_CHECK(a.samples[i].t == b.samples[i].t);
    FUZZ_CHECK(a.samples[i].acc == b.samples[i].acc);
    FUZZ_CHECK(a.samples[i].seq == b.samples[i].seq);
  }
  FUZZ_CHECK(a.c.bytes == b.c.bytes && a.c.framesOk == b.c.framesOk);
  FUZZ_CHECK(a.c.crcErrors == b.c.crcErrors && a.c.bytesSkipped == b.c.bytesSkipped);
  FUZZ_CHECK(a.c.lostSamples == b.c.lostSamples && a.c.rejectedSamples == b.c.rejectedSamples);
  FUZZ_CHECK(a.c.textLines == b.c.textLines && a.c.badTextLines == b.c.badTextLines);
  FUZZ_CHECK(a.encoding == b.encoding);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (Encoding e : {Encoding::Auto, Encoding::Binary, Encoding::Text, Encoding::XImu3}) {
    const Run whole = decode(data, size, e, false);
    checkSamples(whole);
    FUZZ_CHECK(whole.c.bytes == size);
    if (whole.encoding == Encoding::Binary) {
      FUZZ_CHECK(whole.c.bytesOutsideGoodFrames <= size);
    }
    const Run chunked = decode(data, size, e, true);
    checkSame(whole, chunked);
  }
  return 0;
}
