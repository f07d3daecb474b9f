#include "nav/io/stream_file.hpp"

#include "nav/io/openshoe.hpp"
#include "nav/io/stream_decoder.hpp"

#include <algorithm>
#include <cstdio>
#include <string_view>
#include <utility>

namespace footnav::io {
namespace {

constexpr std::size_t kSniffBytes = 16384;

std::span<const std::uint8_t> head(std::span<const std::uint8_t> bytes) {
  return bytes.first(std::min(bytes.size(), kSniffBytes));
}

void say(LogStats& st, const std::string& name, std::string text) {
  if (st.warnings.size() < 20) st.warnings.push_back(name + ": " + std::move(text));
}

std::string n(std::uint64_t v) { return std::to_string(v); }

void decodeFnb1OrText(std::span<const std::uint8_t> bytes, const std::string& name, StreamKind kind,
                      WalkLog& log) {
  StreamDecoder dec(kind == StreamKind::Text ? Encoding::Text : Encoding::Binary);
  dec.feed(bytes, log.samples);
  dec.finish(log.samples);
  const DecoderCounters& c = dec.counters();
  log.meta = dec.deviceInfo();
  log.rateHz = dec.announcedRateHz();
  LogStats& st = log.stats;
  st.lostSamples = c.lostSamples;
  st.duplicateRows = c.duplicateSamples;
  st.nonIncreasingRows = c.nonIncreasingTime;
  // Rows are samples the receiver decoded (kept, repeated or not advancing);
  // what it could not decode is the link's damage (streamDamaged).
  st.skippedRows = c.duplicateSamples + c.nonIncreasingTime;
  st.rows = log.samples.size() + st.skippedRows;
  st.streamDamaged = c.rejectedSamples +
                     (kind == StreamKind::Text ? c.badTextLines : c.crcErrors + c.badLengthFrames);
  if (kind == StreamKind::Fnb1 && (c.crcErrors > 0 || c.bytesSkipped > 0)) {
    say(st, name,
        "FNB1 stream: " + n(c.crcErrors) + " frames with a bad CRC, " + n(c.bytesSkipped) +
            " bytes skipped while hunting for sync, " + n(c.unknownFrames) +
            " frames of unknown type, " + n(c.badLengthFrames) + " of a wrong length");
  }
  if (c.badTextLines > 0) {
    say(st, name, n(c.badTextLines) + " text lines that did not parse skipped");
  }
  if (c.rejectedSamples > 0) {
    say(st, name, n(c.rejectedSamples) + " samples with impossible values skipped");
  }
  if (c.duplicateSamples + c.nonIncreasingTime > 0) {
    say(st, name,
        n(c.duplicateSamples) + " repeated and " + n(c.nonIncreasingTime) +
            " non-advancing samples skipped");
  }
  if (c.lostSamples > 0) {
    say(st, name,
        "about " + n(c.lostSamples) + " samples lost in gaps of the " +
            (kind == StreamKind::Text ? "time column" : "sample counter"));
  }
  if (c.seqResets > 0) {
    say(st, name, n(c.seqResets) + " module restarts (the sample counter jumped back)");
  }
  if (c.moduleFaults > 0 || c.moduleOverruns > 0) {
    say(st, name,
        "the module reported " + n(c.moduleFaults) + " sensor faults and " + n(c.moduleOverruns) +
            " buffer overruns");
  }
  st.clippedSamples = c.clippedSamples;
}

void decodeOpenShoe(std::span<const std::uint8_t> bytes, const std::string& name, WalkLog& log) {
  openshoe::Decoder dec;
  std::vector<openshoe::StepDisplacement> steps;
  dec.feed(bytes, log.samples, steps);
  dec.finish();
  const openshoe::DecoderCounters& c = dec.counters();
  LogStats& st = log.stats;
  st.duplicateRows = c.duplicatePackages;
  st.skippedRows = c.duplicatePackages;
  st.rows = log.samples.size() + st.skippedRows;
  st.streamDamaged = c.rejectedSamples + c.checksumErrors;
  st.lostSamples = c.lostPackages;
  if (c.checksumErrors > 0 || c.bytesSkipped > 0) {
    say(st, name,
        "OpenShoe stream: " + n(c.checksumErrors) + " packages with a bad sum, " +
            n(c.bytesSkipped) + " bytes in no good package");
  }
  if (c.lostPackages > 0) say(st, name, "about " + n(c.lostPackages) + " packages lost");
  if (c.steps > 0) {
    say(st, name,
        n(c.steps) + " step-wise dead-reckoning packages (the module's own solution) not used");
  }
  if (c.rejectedSamples > 0) {
    say(st, name, n(c.rejectedSamples) + " samples with impossible values skipped");
  }
  log.meta.emplace_back("openshoe_timestamp_hz", "64000000");
}

}  // namespace

std::string describe(StreamKind k) {
  switch (k) {
    case StreamKind::Fnb1:
      return "FNB1 byte stream";
    case StreamKind::Text:
      return "text-protocol capture";
    case StreamKind::OpenShoe:
      return "OpenShoe byte stream";
    case StreamKind::None:
      break;
  }
  return "no stream";
}

StreamKind sniffBinaryStream(std::span<const std::uint8_t> bytes) {
  const auto h = head(bytes);
  {
    // serial-protocol.md 3: two frames with good CRCs select binary.
    StreamDecoder dec(Encoding::Auto);
    std::vector<ImuSample> out;
    dec.feed(h, out);
    if (dec.encoding() == Encoding::Binary && dec.counters().framesOk >= 2) return StreamKind::Fnb1;
  }
  {
    openshoe::Decoder dec;
    std::vector<ImuSample> out;
    std::vector<openshoe::StepDisplacement> steps;
    dec.feed(h, out, steps);
    const auto& c = dec.counters();
    if (c.packages >= 2 && c.packages > c.checksumErrors) return StreamKind::OpenShoe;
  }
  return StreamKind::None;
}

bool looksLikeTextStream(std::span<const std::uint8_t> bytes) {
  StreamDecoder dec(Encoding::Auto);
  std::vector<ImuSample> out;
  dec.feed(head(bytes), out);
  return dec.encoding() == Encoding::Text && !out.empty();
}

WalkLog decodeStreamFile(std::span<const std::uint8_t> bytes, const std::string& name,
                         StreamKind kind) {
  WalkLog log;
  switch (kind) {
    case StreamKind::Fnb1:
    case StreamKind::Text:
      decodeFnb1OrText(bytes, name, kind, log);
      log.format = kind == StreamKind::Text ? LogFormat::Text : LogFormat::Fnb1;
      break;
    case StreamKind::OpenShoe:
      decodeOpenShoe(bytes, name, log);
      log.format = LogFormat::OpenShoeStream;
      break;
    case StreamKind::None:
      throw InputError(name, 0, "not a byte stream footnav decodes");
  }
  if (log.samples.empty()) {
    throw InputError(name, 0,
                     "a " + describe(kind) + " of " + std::to_string(bytes.size()) +
                         " bytes without one sample in it");
  }
  log.meta.emplace_back("format", toString(log.format));
  log.meta.emplace_back("source", name);
  log.hasMag = std::any_of(log.samples.begin(), log.samples.end(),
                           [](const ImuSample& s) { return s.hasMag(); });
  if (!(log.rateHz > 0)) log.rateHz = medianRateHz(log.samples);
  return log;
}

}  // namespace footnav::io
