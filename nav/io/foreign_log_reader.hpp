// Internal to nav/io: the walk layouts without a one-row CSV header
// (gaitmap, OpenShoe data_inert.txt, raw6), told apart by content.
#pragma once

#include "nav/io/log_io.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace footnav::io::detail {

/// Gaitmap, OpenShoe or Raw6 when the text's first lines look like one; Auto otherwise.
[[nodiscard]] LogFormat sniffForeignLayout(std::string_view text);
[[nodiscard]] bool isForeignLayout(LogFormat f);
/// Fills log.samples (and `sampleLines`, the line of each), log.stats.rows and
/// the skip counters, and layout metadata. Throws InputError.
void parseForeignLog(std::string_view text, const std::string& name, const ReadOptions& opts,
                     LogFormat format, WalkLog& log, std::vector<std::size_t>& sampleLines);

}  // namespace footnav::io::detail
