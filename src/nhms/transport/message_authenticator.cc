#include "nhms/transport/message_authenticator.h"

#include <algorithm>

#include <openssl/core_names.h>
#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/params.h>

#include "nhms/core/errors.h"

namespace nhms {

struct MessageAuthenticator::OpenSsl {
  EVP_MAC* mac = nullptr;
  EVP_MAC_CTX* context = nullptr;
};

MessageAuthenticator::MessageAuthenticator(const MessageKey& key) : openssl_(new OpenSsl) {
  openssl_->mac = EVP_MAC_fetch(nullptr, "HMAC", nullptr);
  if (openssl_->mac != nullptr) openssl_->context = EVP_MAC_CTX_new(openssl_->mac);
  char digest[] = "SHA256";
  const OSSL_PARAM params[] = {OSSL_PARAM_construct_utf8_string(OSSL_MAC_PARAM_DIGEST, digest, 0),
                               OSSL_PARAM_END};
  // Keyed once: each message re-initialises the context with this key (a null key below).
  if (openssl_->context == nullptr ||
      EVP_MAC_init(openssl_->context, key.bytes().data(), key.bytes().size(), params) != 1) {
    EVP_MAC_CTX_free(openssl_->context);
    EVP_MAC_free(openssl_->mac);
    delete openssl_;
    throw RuntimeFault("cannot set up HMAC-SHA-256: OpenSSL has no HMAC or SHA-256");
  }
}

MessageAuthenticator::~MessageAuthenticator() {
  EVP_MAC_CTX_free(openssl_->context);
  EVP_MAC_free(openssl_->mac);
  delete openssl_;
}

void MessageAuthenticator::Compute(const std::string& channel, const std::uint8_t* data, int size,
                                   std::uint8_t (&mac)[kMacBytes]) {
  static constexpr unsigned char kSeparator = 0;
  std::size_t length = 0;
  EVP_MAC_CTX* context = openssl_->context;
  if (EVP_MAC_init(context, nullptr, 0, nullptr) != 1 ||
      EVP_MAC_update(context, reinterpret_cast<const unsigned char*>(channel.data()),
                     channel.size()) != 1 ||
      EVP_MAC_update(context, &kSeparator, 1) != 1 ||
      EVP_MAC_update(context, data, static_cast<std::size_t>(size - kMacBytes)) != 1 ||
      EVP_MAC_final(context, mac, &length, sizeof mac) != 1 || length != sizeof mac) {
    throw RuntimeFault("HMAC-SHA-256 of a message on " + channel + " failed (OpenSSL)");
  }
}

void MessageAuthenticator::Sign(const std::string& channel, std::uint8_t* data, int size) {
  std::uint8_t mac[kMacBytes];
  Compute(channel, data, size, mac);
  std::copy(mac, mac + kMacBytes, data + size - kMacBytes);
}

bool MessageAuthenticator::Verifies(const std::string& channel, const std::uint8_t* data,
                                    int size) {
  if (size < kMacBytes) return false;
  std::uint8_t mac[kMacBytes];
  Compute(channel, data, size, mac);
  return CRYPTO_memcmp(mac, data + size - kMacBytes, kMacBytes) == 0;
}

}  // namespace nhms
