#pragma once
// Recorded (test) data for hbm post: CSV (time plus channels, units in the header) and
// ISO-MME folders (ISO/TS 13499). Formats: docs/user-guide.md, "hbm post". The ISO-MME
// layout is written from memory of the format, not from the standard's text.

#include <filesystem>
#include <string_view>
#include <vector>

#include "post/channels.hpp"

namespace hbm::post {

/// Every channel of one recorded file or folder, values in SI (post/units.hpp).
struct RecordedData {
  std::filesystem::path path;
  std::vector<Channel> channels;
  /// The channel of that name (CSV header name; ISO-MME channel code or channel name);
  /// std::invalid_argument naming the file and the channels it has when missing.
  const Channel& channel(std::string_view name) const;
};

/// CSV: a header row "time [s], name [unit], ..." (time first; units from parse_unit),
/// then one row of numbers per sample, comma separated; blank lines and lines starting
/// with '#' are skipped. Errors name the file, the line and the field.
RecordedData read_csv(const std::filesystem::path& path);

/// ISO-MME folder (the folder, or its .mme file): DIR/NAME.mme (test header),
/// DIR/Channel/NAME.chn ("Number of channels", "Name of channel 001", ...) and one file
/// DIR/Channel/NAME.001, .002, ... per channel: "Key :value" header lines ("Channel code",
/// "Unit", "Time of first sample", "Sampling interval", "Number of samples", ...) followed
/// by one value per line. Errors name the file, the line and the key.
RecordedData read_iso_mme(const std::filesystem::path& path);

/// ISO-MME for a folder or a .mme file, else CSV.
RecordedData read_recorded(const std::filesystem::path& path);

}  // namespace hbm::post
