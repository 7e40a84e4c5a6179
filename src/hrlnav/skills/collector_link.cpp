#include "hrlnav/skills/collector_link.hpp"

#include <cstring>

#include "hrlnav/core/error.hpp"

namespace hrlnav {

// [u32 header length][header: JSON text][payload]
std::vector<std::uint8_t> pack_message(const nlohmann::json& header, std::span<const std::uint8_t> payload) {
  const std::string text = header.dump();
  const auto length = static_cast<std::uint32_t>(text.size());
  std::vector<std::uint8_t> out;
  const auto append = [&out](const void* data, std::size_t n) {
    const std::size_t at = out.size();
    out.resize(at + n);
    if (n > 0) std::memcpy(&out[at], data, n);
  };
  append(&length, sizeof length);
  append(text.data(), text.size());
  append(payload.data(), payload.size());
  return out;
}

std::pair<nlohmann::json, std::span<const std::uint8_t>> unpack_message(std::span<const std::uint8_t> bytes,
                                                                        const std::string& source) {
  std::uint32_t length = 0;
  if (bytes.size() < sizeof length) throw InputError(source, "message", "shorter than its header's length");
  std::memcpy(&length, bytes.data(), sizeof length);
  if (length > bytes.size() - sizeof length) throw InputError(source, "message", "its header runs past its end");
  const auto* text = reinterpret_cast<const char*>(bytes.data() + sizeof length);
  nlohmann::json header = nlohmann::json::parse(text, text + length, nullptr, false);
  if (header.is_discarded() || !header.is_object()) throw InputError(source, "message", "its header is not JSON");
  return {std::move(header), bytes.subspan(sizeof length + length)};
}

}  // namespace hrlnav
