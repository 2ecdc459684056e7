#pragma once

/// Optional authentication of joint_state_t and joint_command_t with a shared key
/// (docs/security.md): libsodium's crypto_auth (HMAC-SHA-512-256) over the encoded message
/// with its tag field zeroed. The tag field, `uint8_t auth_tag[32]`, is the last field of both
/// messages, so in the encoding it is the last kAuthTagBytes bytes.

#include <sodium.h>

#include <cstdint>
#include <string>

#include "transport/lcm_bus.h"

namespace augtask {

inline constexpr int kAuthKeyBytes = 32;  ///< crypto_auth_KEYBYTES
inline constexpr int kAuthTagBytes = 32;  ///< crypto_auth_BYTES, the size of auth_tag

/// A shared key, or none. Without a key Sign() does nothing (the tag stays zero) and Verify()
/// accepts everything: the behaviour of a run without authentication. The tag is libsodium's
/// crypto_auth of the message; the HMAC state after the key's inner and outer pads is kept
/// (computed once), which saves two of the six SHA-512 compressions of a state's tag.
class MessageAuth {
 public:
  MessageAuth() = default;  ///< no key
  ~MessageAuth();           ///< wipes the key
  MessageAuth(const MessageAuth& other);
  MessageAuth& operator=(const MessageAuth& other);

  /// Reads a key file: exactly kAuthKeyBytes bytes, a regular file that other users can
  /// neither read nor write, not all zero.
  /// @throws std::runtime_error "FILE: auth key: PROBLEM (make one with: ...)" otherwise.
  static MessageAuth FromKeyFile(const std::string& path);
  /// The key as given (kAuthKeyBytes bytes), for tests and benchmarks.
  static MessageAuth FromKey(const uint8_t* key);

  bool enabled() const noexcept { return enabled_; }

  /// Writes the tag of `encoded[0, size)` (computed with its last kAuthTagBytes bytes, the
  /// tag field, zeroed) into those bytes. No-op without a key or if size < kAuthTagBytes.
  /// noexcept, no allocation.
  void Sign(uint8_t* encoded, int size) const noexcept;

  /// True if `data[0, size)` carries the right tag in its last kAuthTagBytes bytes (always true
  /// without a key). The message is copied into `scratch` (capacity bytes) to zero its tag
  /// field; too large a message is false. Constant time in the tag. noexcept, no allocation.
  bool Verify(const void* data, uint32_t size, uint8_t* scratch, int capacity) const noexcept;

 private:
  /// crypto_auth of `data[0, size)` into `tag`, from the keyed state.
  void Tag(const uint8_t* data, uint32_t size, uint8_t* tag) const noexcept;

  bool enabled_ = false;
  crypto_auth_hmacsha512256_state keyed_{};  ///< HMAC state after the key's pads
};

/// Encodes `msg` into `buffer`, signs it with `auth` and
/// publishes it on `channel`. False if it does not fit or LCM refuses. No allocation.
template <typename Msg>
bool PublishAuthenticated(const LcmBus& bus, const std::string& channel, const Msg& msg,
                          uint8_t* buffer, int capacity, const MessageAuth& auth) noexcept {
  const int size = msg.getEncodedSize();
  if (size > capacity || msg.encode(buffer, 0, capacity) < 0) return false;
  auth.Sign(buffer, size);
  return lcm_publish(bus.get(), channel.c_str(), buffer, static_cast<unsigned>(size)) == 0;
}

}  // namespace augtask
