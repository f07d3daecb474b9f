// The OpenShoe / oblu decoder on arbitrary bytes: never crashes, and is
// independent of how the bytes are chunked.
#include "fuzz_check.hpp"
#include "nav/io/openshoe.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace {

namespace os = footnav::io::openshoe;

struct Run {
  std::vector<footnav::ImuSample> samples;
  std::vector<os::StepDisplacement> steps;
  os::DecoderCounters c;
  std::vector<std::uint16_t> acks;
};

Run decode(const std::uint8_t* data, std::size_t size, bool chunked, os::PayloadLayout layout) {
  os::DecoderOptions opts;
  opts.layout = layout;
  os::Decoder dec(opts);
  Run r;
  std::size_t pos = 0;
  std::size_t i = 0;
  while (pos < size) {
    const std::size_t n =
        chunked ? std::min<std::size_t>(size - pos, data[i++ % size] % 29 + 1) : size - pos;
    dec.feed({data + pos, n}, r.samples, r.steps);
    pos += n;
  }
  dec.finish();
  r.c = dec.counters();
  r.acks = dec.takePendingAcks();
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (auto layout : {os::PayloadLayout::Auto, os::PayloadLayout::RawImu}) {
    const Run a = decode(data, size, false, layout);
    const Run b = decode(data, size, true, layout);
    FUZZ_CHECK(a.c.bytes == size && b.c.bytes == size);
    FUZZ_CHECK(a.samples.size() == b.samples.size() && a.steps.size() == b.steps.size());
    FUZZ_CHECK(a.c.bytesSkipped == b.c.bytesSkipped && a.c.packages == b.c.packages);
    FUZZ_CHECK(a.acks == b.acks);
    FUZZ_CHECK(a.c.packages == a.acks.size());
    double last = -1.0;
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
      FUZZ_CHECK(a.samples[i].t == b.samples[i].t && a.samples[i].t > last);
      FUZZ_CHECK(a.samples[i].acc.allFinite() && a.samples[i].gyr.allFinite());
      last = a.samples[i].t;
    }
    for (const auto& s : a.steps) FUZZ_CHECK(std::isfinite(s.dx) && std::isfinite(s.dtheta));
  }
  return 0;
}
