#include "content_id.hpp"

#include <openssl/evp.h>

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>

namespace m3plan::server {

std::string contentId(std::string_view kind, const std::vector<std::string_view>& parts) {
  const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  if (!context || EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("SHA-256 is not available");
  }
  for (const auto part : parts) {
    const std::uint64_t size = part.size();
    std::array<unsigned char, 8> prefix{};
    for (int k = 0; k < 8; ++k) prefix[static_cast<std::size_t>(k)] = static_cast<unsigned char>(size >> (8 * k));
    EVP_DigestUpdate(context.get(), prefix.data(), prefix.size());
    EVP_DigestUpdate(context.get(), part.data(), part.size());
  }
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  EVP_DigestFinal_ex(context.get(), digest.data(), &length);
  static constexpr char kHex[] = "0123456789abcdef";
  std::string id(kind);
  id += '-';
  for (int k = 0; k < 8; ++k) {
    id += kHex[digest[static_cast<std::size_t>(k)] >> 4];
    id += kHex[digest[static_cast<std::size_t>(k)] & 15];
  }
  return id;
}

}  // namespace m3plan::server
