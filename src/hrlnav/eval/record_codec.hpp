#pragma once
// Evaluated episodes as bytes and back, exactly (CBOR: every double keeps its 8 bytes),
// so that episodes run in other processes merge into one result identical to a
// single-process run's.
#include <cstdint>
#include <string>
#include <vector>

#include "hrlnav/eval/evaluation.hpp"

namespace hrlnav {

std::vector<std::uint8_t> encode_records(const std::vector<EpisodeRecord>& records);
/// Throws std::runtime_error naming `source` for bytes that are not encode_records' output.
std::vector<EpisodeRecord> decode_records(const std::vector<std::uint8_t>& bytes, const std::string& source);

}  // namespace hrlnav
