// The pipeline's optional prefilter stage: wavelet denoising of the accelerometer and
// gyroscope triads (seed paper 3.3.1; algorithms.md 10; PrefilterConfig in nav/config.hpp).
// Both triads, all three axes each: never one axis of a triad alone (algorithms.md 10.5).
#pragma once

#include "nav/analysis/wavelet.hpp"
#include "nav/config.hpp"
#include "nav/io/log_io.hpp"
#include "nav/types.hpp"

#include <array>
#include <cstddef>
#include <deque>
#include <span>
#include <vector>

namespace footnav::analysis {

/// The six IMU channels, in log column order.
enum class Channel { Ax, Ay, Az, Gx, Gy, Gz };
inline constexpr std::array<Channel, 6> kImuChannels = {Channel::Ax, Channel::Ay, Channel::Az,
                                                        Channel::Gx, Channel::Gy, Channel::Gz};

/// wden options of a PrefilterConfig; throws std::invalid_argument for an unknown
/// wavelet, threshold rule or scaling name.
[[nodiscard]] WdenOptions wdenOptions(const PrefilterConfig& cfg);

/// Offline: denoises the chosen channels of `samples` in place, each channel as one
/// signal (wden over the whole record). Throws InsufficientSamplesError when the record
/// is shorter than cfg.level needs, std::invalid_argument for a non-finite value (naming
/// the channel and sample). Ignores cfg.enabled: the caller decides whether to filter.
void denoiseSamples(std::vector<ImuSample>& samples, const PrefilterConfig& cfg,
                    std::span<const Channel> channels = kImuChannels);

/// Offline: denoises acc and gyro (all 6 channels) of a whole walk log in place; t, mag,
/// seq and the metadata are unchanged. Same errors as denoiseSamples.
void denoiseLog(io::WalkLog& log, const PrefilterConfig& cfg);

/// Live: block-wise wden on overlapping windows with a fixed delay.
///
/// Window B = 4 Q samples, Q = floor(round(blockSeconds * rateHz) / 4). Window k >= 1
/// covers stream samples [2Qk - Q, 2Qk + 3Q) and contributes only its central half
/// [2Qk, 2Qk + 2Q) (a quarter-window margin on each side); window 0 covers [0, 3Q) and
/// contributes [0, 2Q). So windows overlap by half and no output sample comes from the
/// edge of a window except at the very start and end of the stream. Every output
/// sample k is released by the push of input k + D with
///     D = 3 Q - 1 samples  (about 0.75 * blockSeconds; 191 samples = 1.91 s at the
///                           defaults 2.56 s and 100 Hz),
/// so the delay is fixed: push n returns exactly sample n - D once n >= D, and nothing
/// before. finish() releases the last D samples (the tail from a final window of the
/// last B samples). Samples keep their own t, mag and seq: a consumer that stamps
/// results with the sample's t is delayed consistently, never mixed with raw samples.
class SlidingDenoiser {
 public:
  /// Throws std::invalid_argument for bad names or rate, InsufficientSamplesError when
  /// the window B is shorter than cfg.level needs (the message gives the block length).
  explicit SlidingDenoiser(const PrefilterConfig& cfg, double rateHz);

  [[nodiscard]] std::size_t delaySamples() const { return 3 * m_quarter - 1; }
  [[nodiscard]] std::size_t windowSamples() const { return 4 * m_quarter; }
  /// Samples finish() passed through undenoised because the whole stream was shorter
  /// than the level needs (0 otherwise).
  [[nodiscard]] std::size_t rawPassedThrough() const { return m_rawPassed; }

  /// Appends at most one denoised sample (input number pushed - 1 - D) to `out`.
  void push(const ImuSample& s, std::vector<ImuSample>& out);
  /// Appends every sample not yet released, in order; the denoiser is then empty and
  /// can start a new stream.
  void finish(std::vector<ImuSample>& out);

 private:
  void processWindow(std::size_t first, std::size_t count, std::size_t keepFrom,
                     std::size_t keepEnd);

  WdenOptions m_opt;
  Wavelet m_wavelet;
  std::size_t m_quarter = 0;
  std::size_t m_minSamples = 0;
  std::deque<ImuSample> m_raw;    ///< the last up to B raw samples
  std::size_t m_rawFirst = 0;     ///< stream index of m_raw.front()
  std::deque<ImuSample> m_ready;  ///< denoised, not yet released
  std::size_t m_readyEnd = 0;     ///< stream index one past the last ready sample
  std::size_t m_received = 0;
  std::size_t m_released = 0;
  std::size_t m_nextWindow = 0;  ///< k of the next window
  std::size_t m_rawPassed = 0;
};

}  // namespace footnav::analysis
