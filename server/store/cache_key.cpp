#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "server/store/result_cache.hpp"

namespace aeroresp::server {

std::string cache_key(std::string_view kind, std::string_view key_material) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a offset basis
  for (const char c : key_material) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;  // FNV prime
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return std::string(kind) + ":" + hex;
}

}  // namespace aeroresp::server
