// Offline and sliding wavelet prefilter (algorithms.md 10; PrefilterConfig).
#include "nav/analysis/prefilter.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace footnav::analysis {
namespace {

constexpr const char* kChannelNames[] = {"ax", "ay", "az", "gx", "gy", "gz"};

double& channelRef(ImuSample& s, Channel c) {
  const int i = static_cast<int>(c);
  return i < 3 ? s.acc[i] : s.gyr[i - 3];
}

double channelValue(const ImuSample& s, Channel c) {
  const int i = static_cast<int>(c);
  return i < 3 ? s.acc[i] : s.gyr[i - 3];
}

/// Denoises channel c of samples [begin, end) of a container; returns the wden result.
template <typename Container>
std::vector<double> denoiseChannel(const Container& samples, std::size_t begin, std::size_t end,
                                   Channel c, const Wavelet& w, const WdenOptions& opt) {
  std::vector<double> x(end - begin);
  for (std::size_t i = begin; i < end; ++i) {
    x[i - begin] = channelValue(samples[i], c);
    if (!std::isfinite(x[i - begin])) {
      throw std::invalid_argument(std::string("prefilter: channel ") +
                                  kChannelNames[static_cast<int>(c)] + " of sample " +
                                  std::to_string(i) + " is not finite");
    }
  }
  return wden(x, w, opt).signal;
}

}  // namespace

WdenOptions wdenOptions(const PrefilterConfig& cfg) {
  WdenOptions o;
  o.wavelet = cfg.wavelet;
  o.level = cfg.level;
  o.rule = thresholdRuleFromString(cfg.threshold);
  o.soft = cfg.soft;
  o.scaling = noiseScalingFromString(cfg.scaling);
  o.levelCheck = LevelCheck::Strict;
  return o;
}

void denoiseSamples(std::vector<ImuSample>& samples, const PrefilterConfig& cfg,
                    std::span<const Channel> channels) {
  const WdenOptions opt = wdenOptions(cfg);
  const Wavelet w = waveletByName(opt.wavelet);
  // Compute every channel first, so an error leaves the samples untouched.
  std::vector<std::vector<double>> out;
  for (Channel c : channels) {
    out.push_back(denoiseChannel(samples, 0, samples.size(), c, w, opt));
  }
  for (std::size_t k = 0; k < channels.size(); ++k) {
    for (std::size_t i = 0; i < samples.size(); ++i)
      channelRef(samples[i], channels[k]) = out[k][i];
  }
}

void denoiseLog(io::WalkLog& log, const PrefilterConfig& cfg) {
  denoiseSamples(log.samples, cfg, kImuChannels);
}

SlidingDenoiser::SlidingDenoiser(const PrefilterConfig& cfg, double rateHz)
    : m_opt(wdenOptions(cfg)), m_wavelet(waveletByName(m_opt.wavelet)) {
  if (!(rateHz > 0.0) || !std::isfinite(rateHz)) {
    throw std::invalid_argument("prefilter: sample rate must be positive, got " +
                                std::to_string(rateHz));
  }
  if (m_opt.level < 1) {
    throw std::invalid_argument("prefilter: level must be at least 1, got " +
                                std::to_string(m_opt.level));
  }
  const double block = std::round(cfg.blockSeconds * rateHz);
  m_quarter = block >= 4.0 && std::isfinite(block) ? static_cast<std::size_t>(block) / 4 : 0;
  m_minSamples = minSamplesForLevel(m_opt.level, m_wavelet.length());
  // The first window has 3 Q samples; it must be long enough for the level.
  if (3 * m_quarter < m_minSamples) {
    const std::size_t needQ = (m_minSamples + 2) / 3;
    throw InsufficientSamplesError(
        "prefilter: block of " + std::to_string(cfg.blockSeconds) + " s at " +
            std::to_string(rateHz) + " Hz is too short for " + m_opt.wavelet + " level " +
            std::to_string(m_opt.level) + ": the first window (3/4 of the block) needs " +
            std::to_string(m_minSamples) + " samples, i.e. blockSeconds >= " +
            std::to_string(4.0 * static_cast<double>(needQ) / rateHz),
        4 * needQ, 4 * m_quarter);
  }
}

void SlidingDenoiser::processWindow(std::size_t first, std::size_t count, std::size_t keepFrom,
                                    std::size_t keepEnd) {
  const std::size_t off = first - m_rawFirst;
  std::vector<std::vector<double>> out;
  out.reserve(kImuChannels.size());
  for (Channel c : kImuChannels) {
    out.push_back(denoiseChannel(m_raw, off, off + count, c, m_wavelet, m_opt));
  }
  for (std::size_t i = keepFrom; i < keepEnd; ++i) {
    ImuSample s = m_raw[i - m_rawFirst];
    for (std::size_t k = 0; k < kImuChannels.size(); ++k) {
      channelRef(s, kImuChannels[k]) = out[k][i - first];
    }
    m_ready.push_back(s);
  }
  m_readyEnd = keepEnd;
}

void SlidingDenoiser::push(const ImuSample& s, std::vector<ImuSample>& out) {
  const std::size_t q = m_quarter;
  m_raw.push_back(s);
  ++m_received;
  if (m_raw.size() > 4 * q) {
    m_raw.pop_front();
    ++m_rawFirst;
  }
  const std::size_t k = m_nextWindow;
  if (m_received == 2 * q * k + 3 * q) {  // window k is complete
    const std::size_t first = k == 0 ? 0 : 2 * q * k - q;
    processWindow(first, m_received - first, 2 * q * k, 2 * q * k + 2 * q);
    ++m_nextWindow;
  }
  const std::size_t d = delaySamples();
  if (m_received > d) {
    // Sample m_received - 1 - d is always ready here: window k, completed by the push of
    // 2Qk + 3Q - 1, makes [2Qk, 2Qk + 2Q) ready, and 2Qk + 3Q - 1 - D = 2Qk.
    if (m_ready.empty()) throw std::logic_error("SlidingDenoiser: schedule broken");
    out.push_back(m_ready.front());
    m_ready.pop_front();
    ++m_released;
  }
}

void SlidingDenoiser::finish(std::vector<ImuSample>& out) {
  if (m_received > m_readyEnd) {
    const std::size_t count = std::min(m_received, 4 * m_quarter);
    const std::size_t first = m_received - count;
    if (count >= m_minSamples) {
      processWindow(first, count, m_readyEnd, m_received);
    } else {
      // The whole stream is shorter than the level needs: released as measured, counted.
      for (std::size_t i = m_readyEnd; i < m_received; ++i)
        m_ready.push_back(m_raw[i - m_rawFirst]);
      m_rawPassed += m_received - m_readyEnd;
      m_readyEnd = m_received;
    }
  }
  for (const auto& s : m_ready) out.push_back(s);
  m_released += m_ready.size();
  m_ready.clear();
  m_raw.clear();
  m_rawFirst = m_received = m_released = m_readyEnd = m_nextWindow = 0;
}

}  // namespace footnav::analysis
